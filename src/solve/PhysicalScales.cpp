#include "solve/PhysicalScales.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/InputError.hpp"

namespace pfem {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

bool inRange(double value) {
  const double magnitude = std::abs(value);
  return std::isfinite(value) && (magnitude == 0 || (magnitude >= PhysicalScaleLimits::smallest &&
                                                     magnitude <= PhysicalScaleLimits::largest));
}

}  // namespace

void checkPhysicalScales(const std::filesystem::path& caseDir, const CaseState& state,
                         const TransportProperties& transport, const BodyForce& bodyForce,
                         const ControlDict& control, const TimeStepControls& limits) {
  const std::filesystem::path constant = caseDir / "constant";
  const std::string gravityFile = (constant / "g").string();
  const std::string transportFile = (constant / "transportProperties").string();
  const std::string bodyForceSource = bodyForce.groundMotion()
                                          ? "|g| + max |a| (constant/g, constant/groundMotion)"
                                          : "|g| (constant/g)";
  // "<what> <value> <unit> is outside ...; <context>" at file and key.
  auto refuse = [](const std::string& file, const std::string& key, const std::string& what,
                   double value, const std::string& unit, const std::string& context) {
    throw InputError(SourceLocation{file, 0, 0}, key,
                     what + " " + number(value) + " " + unit +
                         " is outside the range the solver computes in (zero, or 1e-150 to "
                         "1e150 in magnitude, so that products and squares of the scales stay "
                         "finite doubles)" +
                         (context.empty() ? "" : "; " + context));
  };

  // The body force, from its components (|g| of (0 1e308) overflows).
  const Vector& g = bodyForce.gravity();
  const std::string gText = "(" + number(g[0]) + " " + number(g[1]) + ")";
  if (!inRange(g.cwiseAbs().maxCoeff()) || !inRange(g.norm()))
    throw InputError(SourceLocation{gravityFile, 0, 0}, "value",
                     "the gravity " + gText +
                         " m/s^2 is outside the range the solver computes in (|g| zero, or "
                         "1e-150 to 1e150, so that products and squares of the scales stay "
                         "finite doubles); a physical gravity is (0 -9.81)");
  if (const auto& ground = bodyForce.groundMotion(); ground && !inRange(ground->maxMagnitude()))
    refuse(ground->source(), "", "the largest ground acceleration", ground->maxMagnitude(), "m/s^2",
           "");
  const double b = bodyForce.maxMagnitude();
  if (!inRange(b))
    refuse(gravityFile, "value", "the body force's largest magnitude", b, "m/s^2", bodyForceSource);

  // The geometry: the extent of the nodes and the particles' spacing.
  Vector low = Vector::Constant(INFINITY), high = Vector::Constant(-INFINITY);
  double hMin = INFINITY, hMax = 0;
  for (std::size_t n = 0; n < state.nodes.size(); ++n) {
    low = low.cwiseMin(state.nodes.x[n]);
    high = high.cwiseMax(state.nodes.x[n]);
    if (!state.nodes.isWall(n)) {
      hMin = std::min(hMin, state.nodes.h[n]);
      hMax = std::max(hMax, state.nodes.h[n]);
    }
  }
  if (!(hMax > 0)) return;  // no particles: nothing to scale
  const double size = std::max((high - low).maxCoeff(), hMax);
  // The steps the controls allow.
  const double dtMin = limits.minDeltaT;
  const double dtMax = control.adjustTimeStep
                           ? std::min(control.maxDeltaT, control.endTime - control.startTime)
                           : control.deltaT;

  // Under the body force a particle falls its spacing in sqrt(2 h / |b|): no step at least
  // minDeltaT long could follow it.
  if (b > 0 && std::sqrt(2 * hMin / b) < dtMin)
    throw InputError(
        SourceLocation{bodyForce.groundMotion() ? bodyForce.groundMotion()->source() : gravityFile,
                       0, 0},
        bodyForce.groundMotion() ? "" : "value",
        "under a body force of " + number(b) + " m/s^2 (" + bodyForceSource +
            ") a particle falls its spacing " + number(hMin) + " m in " +
            number(std::sqrt(2 * hMin / b)) + " s, less than minDeltaT " + number(dtMin) +
            " s (system/pfemSolution): no step could follow it");

  for (const MaterialProperties& material : transport.materials) {
    const std::string& phase = material.name;
    const double rho = material.law->density();
    std::vector<double> history(material.law->historySize(), 0.0), updated(history.size());
    const double eta =
        material.law->evaluate(Tensor::Zero(), 0.0, 0.0, dtMax, history, updated).viscosity;
    const std::string rhoKey = phase + "/rho", muKey = phase + "/mu";
    if (!inRange(rho)) refuse(transportFile, rhoKey, "the density", rho, "kg/m^3", "");
    if (!inRange(eta)) refuse(transportFile, muKey, "the viscosity at rest", eta, "Pa s", "");
    const std::string sizes = " with the particle spacing " + number(hMin) + " to " + number(hMax) +
                              " m and the case's size " + number(size) + " m";
    const double pressure = rho * b * size;
    if (!inRange(pressure))
      refuse(transportFile, rhoKey, "the pressure scale rho |b| L", pressure, "Pa",
             "rho of " + phase + ", |b| " + number(b) + " m/s^2 from " + bodyForceSource + sizes);
    const std::string stepText = " and steps from minDeltaT " + number(dtMin) + " to " +
                                 number(dtMax) + " s (system/pfemSolution, system/controlDict)";
    for (const double mass : {rho * hMax * hMax / dtMin, rho * hMin * hMin / dtMax})
      if (!inRange(mass))
        refuse(transportFile, rhoKey, "an element's mass over a step rho h^2 / dt", mass,
               "kg/(m s)", "rho of " + phase + sizes + stepText);
    const double stabilization = 2 * rho / dtMin + 8 * eta / (hMin * hMin);
    if (!inRange(stabilization))
      refuse(transportFile, eta > rho / dtMin ? muKey : rhoKey,
             "the stabilization's 2 rho / dt + 8 eta / h^2", stabilization, "kg/(m^3 s)",
             "rho and mu of " + phase + sizes + stepText);
  }
}

}  // namespace pfem
