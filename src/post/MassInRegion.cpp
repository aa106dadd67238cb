#include "post/MassInRegion.hpp"

#include <cmath>
#include <cstdio>

#include "geometry/Scene.hpp"
#include "materials/TransportProperties.hpp"
#include "post/ImpactForce.hpp"

namespace pfem {

bool Region::contains(const Vector& x) const {
  if (box) return (x.array() >= box->min.array()).all() && (x.array() <= box->max.array()).all();
  return (x - point).dot(normal) > 0.0;
}

RegionContent regionContent(const Nodes& nodes, const std::vector<Triangle>& triangles,
                            int material, const Region& region) {
  RegionContent content;
  for (const Triangle& t : triangles) {
    int particles = 0, ofMaterial = 0;
    for (const int v : t) {
      particles += nodes.material[v] >= 0;
      ofMaterial += nodes.material[v] == material;
    }
    if (ofMaterial == 0) continue;
    const Vector a = nodes.x[t[0]], b = nodes.x[t[1]], c = nodes.x[t[2]];
    if (!region.contains((a + b + c) / 3.0)) continue;
    content.meshedArea += triangleArea(a, b, c) * ofMaterial / particles;
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes.material[i] != material) continue;
    const double area = nodes.h[i] * nodes.h[i];
    content.totalArea += area;
    if (!region.contains(nodes.x[i])) continue;
    content.area += area;
    ++content.particles;
  }
  return content;
}

Region halfPlaneBeyondPatch(const CaseState& state, int patch, bool right, const Dictionary& dict) {
  // The polyline's first node is the first node of its first segment, its last the second
  // node of its last one: the segments of a wall come in the order of its points.
  const Segment* first = nullptr;
  const Segment* last = nullptr;
  for (const Segment& s : state.wallSegments)
    if (segmentPatch(state.nodes, s) == patch) {
      if (!first) first = &s;
      last = &s;
    }
  if (!first) dict.error("patch", "the patch has no wall segments in this case");
  const Vector a = state.nodes.x[(*first)[0]], b = state.nodes.x[(*last)[1]];
  const Vector along = b - a;
  if (!(along.norm() > 0)) dict.error("patch", "the patch's first and last nodes coincide");
  Region region;
  region.point = a;
  // The right of the direction (dx, dy) is (dy, -dx).
  region.normal = (right ? Vector(along.y(), -along.x()) : Vector(-along.y(), along.x()));
  region.normal.normalize();
  return region;
}

namespace {

std::vector<std::string> columnsFor(bool width) {
  std::vector<std::string> columns{"time", "mass", "particleMass", "particles",
                                   "particleMassTotal"};
  if (width) columns.emplace_back("massWidth");
  return columns;
}

std::optional<double> readWidth(const Dictionary& dict) {
  if (!dict.found("width")) return std::nullopt;
  const double width = dict.get<double>("width");
  if (!(width > 0) || !std::isfinite(width))
    dict.error("width", "expected a positive out-of-plane width [m]");
  return width;
}

std::string describeRegion(const Dictionary& dict) {
  if (const Dictionary* box = dict.findDict("box")) {
    const BoundingBox b = readBox(*box);
    char text[160];
    std::snprintf(text, sizeof text, "the box (%g %g) to (%g %g)", b.min.x(), b.min.y(), b.max.x(),
                  b.max.y());
    return text;
  }
  if (const Dictionary* h = dict.findDict("halfPlane")) {
    if (h->found("patch"))
      return "the half-plane " + h->get<std::string>("side") + " of patch '" +
             h->get<std::string>("patch") + "' (along its polyline)";
    const Vector p = h->get<Vector>("point"), n = h->get<Vector>("normal");
    char text[160];
    std::snprintf(text, sizeof text, "the half-plane (x - (%g %g)).(%g %g) > 0", p.x(), p.y(),
                  n.x(), n.y());
    return text;
  }
  return "?";
}

}  // namespace

MassInRegion::MassInRegion(const std::string& name, const Dictionary& dict,
                           const FunctionContext& context)
    : name_(name),
      material_(functionMaterial(dict, context)),
      density_(TransportProperties::read(
                   Dictionary::fromFile(context.caseDir / "constant" / "transportProperties"))
                   .materials.at(std::size_t(material_))
                   .law->density()),
      width_(readWidth(dict)),
      file_(postProcessingFile(context.caseDir, name, context.startTimeName, "massInRegion.dat"),
            columnsFor(dict.found("width")),
            {"Mass of '" + dict.get<std::string>("material") + "' in " + describeRegion(dict) +
             " [kg/m of width]: mass, rho * its share of the triangles whose centroid is "
             "there; particleMass, rho * sum of h^2 over its particles there (particles: "
             "their number); particleMassTotal, the same over all its particles" +
             (dict.found("width") ? "; massWidth: mass times the width [kg]" : "")}) {
  dict.checkKeys({"type", "material", "box", "halfPlane", "width"});
  const Dictionary* box = dict.findDict("box");
  const Dictionary* half = dict.findDict("halfPlane");
  if ((box != nullptr) == (half != nullptr))
    dict.error(box ? "halfPlane" : "type",
               "expected one region: box { min (...); max (...); } or halfPlane { point (...); "
               "normal (...); } or halfPlane { patch NAME; side left|right; }");
  if (box) {
    region_ = Region{readBox(*box), Vector::Zero(), Vector::Zero()};
    return;
  }
  if (half->found("patch")) {
    half->checkKeys({"patch", "side"});
    const std::string patch = half->get<std::string>("patch");
    for (std::size_t k = 0; k < context.patchNames.size(); ++k)
      if (context.patchNames[k] == patch) patch_ = int(k);
    if (patch_ < 0) {
      const std::string near = nearestKey(patch, context.patchNames);
      half->error("patch", "no patch '" + patch + "'" +
                               (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                               "; the case's patches are: " + joined(context.patchNames, " "));
    }
    const std::string side = half->get<std::string>("side");
    if (side != "left" && side != "right")
      half->error("side",
                  "expected left or right (of the patch's polyline, from its first "
                  "point to its last), found '" +
                      side + "'");
    rightSide_ = side == "right";
    halfPlaneDict_ = *half;  // the line is known once the walls are: at the first step
    return;
  }
  half->checkKeys({"point", "normal"});
  Region region;
  region.point = half->get<Vector>("point");
  region.normal = half->get<Vector>("normal");
  if (!(region.normal.norm() > 0) || !std::isfinite(region.normal.norm()))
    half->error("normal", "expected a non-zero vector");
  region.normal.normalize();
  region_ = region;
}

void MassInRegion::execute(const CaseState& state) {
  if (!region_) region_ = halfPlaneBeyondPatch(state, patch_, rightSide_, *halfPlaneDict_);
  const RegionContent content = regionContent(state.nodes, state.triangles, material_, *region_);
  last_ = density_ * content.meshedArea;
  lastTime_ = state.time;
  if (last_ > largest_) largest_ = last_, timeOfLargest_ = state.time;
  std::vector<double> row{state.time, last_, density_ * content.area, double(content.particles),
                          density_ * content.totalArea};
  if (width_) row.push_back(*width_ * last_);
  file_.append(row);
}

std::string MassInRegion::progress() const {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%s %.4g", name_.c_str(), last_);
  return buffer;
}

std::string MassInRegion::summary() const {
  char buffer[200];
  std::snprintf(
      buffer, sizeof buffer,
      "%s: largest meshed mass in the region %.6g kg/m at t = %.6g s; at t = %.6g s %.6g kg/m",
      name_.c_str(), largest_, timeOfLargest_, lastTime_, last_);
  return buffer;
}

}  // namespace pfem
