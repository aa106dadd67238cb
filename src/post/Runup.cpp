#include "post/Runup.hpp"

#include <cstdio>
#include <limits>

#include "geometry/Scene.hpp"

namespace pfem {

namespace {

constexpr double none = -std::numeric_limits<double>::infinity();

// The region; InputError when it has no area (no particle can be inside it) or lies
// outside the case's extent (none ever will be).
Polygon readRegion(const Dictionary& dict, const std::optional<BoundingBox>& extent) {
  const Dictionary& region = dict.subDict("region");
  Polygon polygon;
  std::string key;
  if (region.found("points")) {
    region.checkKeys({"points"});
    key = "points";
    polygon = region.get<std::vector<Vector>>("points");
    if (polygon.size() < 3 || findSelfIntersection(polygon) || signedArea(polygon) == 0.0)
      region.error("points", "expected a simple polygon with an area, its points in order");
  } else {
    region.checkKeys({"min", "max"});
    key = "max";
    const Vector min = region.get<Vector>("min"), max = region.get<Vector>("max");
    // Said here rather than by readBox: a flat box is the usual way to give a region with
    // no area (a wall's line instead of a band along it).
    if (!(max.array() > min.array()).all())
      region.error("max",
                   "the region has no area: expected max above min in x and in y (a band "
                   "along the slope, as min (600 0); max (1000 700);)");
    const BoundingBox box = readBox(region);
    polygon = {box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}};
  }
  if (extent) {
    const BoundingBox box = boundingBox(polygon);
    if ((box.max.array() < extent->min.array()).any() ||
        (box.min.array() > extent->max.array()).any())
      region.error(key,
                   "the region is outside the case: expected it to overlap its walls and "
                   "particles, " +
                       describeExtent(*extent));
  }
  return polygon;
}

}  // namespace

double runupElevation(const Nodes& nodes, int material, const Polygon& region, bool countIsolated) {
  const BoundingBox box = boundingBox(region);
  double top = none;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes.isWall(i) || nodes.material[i] != material) continue;
    if (!countIsolated && (nodes.flags[i] & NodeFlag::isolated)) continue;
    const Vector& x = nodes.x[i];
    if (x.y() <= top || (x.array() < box.min.array()).any() || (x.array() > box.max.array()).any())
      continue;
    if (locatePoint(x, region, 0.0) != PointLocation::outside) top = x.y();
  }
  return top;
}

Runup::Runup(const std::string& name, const Dictionary& dict, const FunctionContext& context)
    : name_(name),
      material_(functionMaterial(dict, context)),
      region_(readRegion(dict, context.extent)),
      countIsolated_(!dict.getOrDefault<bool>("ignoreIsolated", true)),
      file_(postProcessingFile(context.caseDir, name, context.startTimeName, "runup.dat"),
            {"time", "elevation", "maximum", "timeOfMaximum"},
            {"Run-up of '" + dict.get<std::string>("material") +
             "': the highest particle in the region [m] (" +
             (countIsolated_ ? "isolated ones included" : "particles in the mesh") +
             "), the maximum so far [m] and its time [s]; -inf: none in the region"}),
      last_(none),
      maximum_(none),
      timeOfMaximum_(std::numeric_limits<double>::quiet_NaN()) {
  dict.checkKeys({"type", "material", "region", "ignoreIsolated"});
}

void Runup::execute(const CaseState& state) {
  last_ = runupElevation(state.nodes, material_, region_, countIsolated_);
  if (last_ > maximum_) maximum_ = last_, timeOfMaximum_ = state.time;
  file_.append({state.time, last_, maximum_, timeOfMaximum_});
}

std::string Runup::summary() const {
  char buffer[160];
  if (maximum_ == none)
    std::snprintf(buffer, sizeof buffer, "%s: no particle reached the region", name_.c_str());
  else
    std::snprintf(buffer, sizeof buffer,
                  "%s: maximum run-up %.6g m at t = %.6g s (%.6g m at the end)", name_.c_str(),
                  maximum_, timeOfMaximum_, last_);
  return buffer;
}

std::string Runup::progress() const {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "runup %.4g", last_);
  return buffer;
}

}  // namespace pfem
