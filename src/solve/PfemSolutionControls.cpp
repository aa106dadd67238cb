#include "solve/PfemSolutionControls.hpp"

#include <cmath>
#include <sstream>

#include "geometry/Scene.hpp"

namespace pfem {

namespace {
double positive(const Dictionary& d, const std::string& key, double fallback) {
  const double v = d.getOrDefault<double>(key, fallback);
  if (!(v > 0)) d.error(key, "expected a positive number, found " + std::to_string(v));
  return v;
}
}  // namespace

PfemSolutionControls PfemSolutionControls::read(const Dictionary& dict) {
  dict.checkKeys({"FoamFile", "remeshing", "timeStepping", "walls", "domain", "nonlinear", "linear",
                  "stabilization", "continuity", "volumeCorrection"});
  PfemSolutionControls c;
  if (const Dictionary* r = dict.findDict("remeshing")) {
    r->checkKeys({"alpha", "qualityDrop", "minQuality", "contactDistance",
                  "maxStepsBetweenRemeshes", "remeshEveryStep", "minParticleDistance",
                  "maxEdgeLength"});
    RemeshingControls& m = c.remeshing;
    m.alpha = readAlpha(*r, "alpha", m.alpha);
    m.qualityDrop = r->getOrDefault<double>("qualityDrop", m.qualityDrop);
    if (!(m.qualityDrop >= 0 && m.qualityDrop < 1))
      r->error("qualityDrop", "expected a fraction in [0, 1)");
    m.minQuality = r->getOrDefault<double>("minQuality", m.minQuality);
    if (!(m.minQuality >= 0 && m.minQuality < 1))
      r->error("minQuality", "expected a shape quality in [0, 1)");
    m.contactDistance = r->getOrDefault<double>("contactDistance", m.contactDistance);
    if (!(m.contactDistance >= 0)) r->error("contactDistance", "expected a number >= 0");
    m.maxStepsBetweenRemeshes =
        r->getOrDefault<int>("maxStepsBetweenRemeshes", m.maxStepsBetweenRemeshes);
    if (m.maxStepsBetweenRemeshes < 1)
      r->error("maxStepsBetweenRemeshes", "expected a whole number >= 1");
    m.remeshEveryStep = r->getOrDefault<bool>("remeshEveryStep", m.remeshEveryStep);
    m.minParticleDistance = r->getOrDefault<double>("minParticleDistance", m.minParticleDistance);
    if (!(m.minParticleDistance >= 0 && m.minParticleDistance < 1))
      r->error("minParticleDistance", "expected a fraction of h in [0, 1)");
    m.maxEdgeLength = r->getOrDefault<double>("maxEdgeLength", m.maxEdgeLength);
    if (!(m.maxEdgeLength == 0 || m.maxEdgeLength > 2 * m.minParticleDistance + 1))
      r->error("maxEdgeLength",
               "expected 0 (off) or a length (times h) above "
               "1 + 2 minParticleDistance, so that halves are not merged again");
    // A kept triangle has a circumradius below alpha h, so no edge of it reaches 2 alpha h:
    // a longer maxEdgeLength would never add a particle.
    if (m.maxEdgeLength >= 2 * m.alpha) {
      const bool given = r->found("maxEdgeLength");
      std::ostringstream message;
      message << "maxEdgeLength " << m.maxEdgeLength << (given ? "" : " (the default)")
              << " below 2 alpha = " << 2 * m.alpha
              << ": the alpha shape keeps no edge that long, so no particle would be added";
      r->error(given ? "maxEdgeLength" : "alpha", "expected " + message.str());
    }
  }
  if (const Dictionary* t = dict.findDict("timeStepping")) {
    t->checkKeys({"minDeltaT", "maxIncrease"});
    c.timeStepping.minDeltaT = positive(*t, "minDeltaT", c.timeStepping.minDeltaT);
    c.timeStepping.maxIncrease = t->getOrDefault<double>("maxIncrease", 1.2);
    if (!(c.timeStepping.maxIncrease >= 1)) t->error("maxIncrease", "expected a factor >= 1");
  }
  if (const Dictionary* w = dict.findDict("walls")) {
    w->checkKeys({"clearance"});
    c.wallClearance = w->getOrDefault<double>("clearance", c.wallClearance);
    if (!(c.wallClearance >= 0 && c.wallClearance < 0.5))
      w->error("clearance", "expected a fraction of h in [0, 0.5)");
  }
  if (const Dictionary* d = dict.findDict("domain")) {
    const BoundingBox box = readBox(*d);
    c.domain = DomainBox{box.min, box.max};
  }
  if (const Dictionary* v = dict.findDict("volumeCorrection")) {
    v->checkKeys({"active", "relaxationSteps"});
    c.volumeCorrection.active = v->getOrDefault<bool>("active", c.volumeCorrection.active);
    c.volumeCorrection.relaxationSteps =
        v->getOrDefault<double>("relaxationSteps", c.volumeCorrection.relaxationSteps);
    // Below one step the controller asks for more than the error and overshoots.
    if (!(c.volumeCorrection.relaxationSteps >= 1))
      v->error("relaxationSteps", "expected a number of steps >= 1, found " +
                                      std::to_string(c.volumeCorrection.relaxationSteps));
  }
  return c;
}

}  // namespace pfem
