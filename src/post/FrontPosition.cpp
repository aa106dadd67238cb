#include "post/FrontPosition.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/DisjointSets.hpp"
#include "geometry/Scene.hpp"

namespace pfem {

std::vector<char> mainBody(const Nodes& nodes, const std::vector<Triangle>& triangles,
                           int material) {
  const int count = static_cast<int>(nodes.size());
  auto ofMaterial = [&](int n) { return !nodes.isWall(n) && nodes.material[n] == material; };
  DisjointSets pieces(nodes.size());
  std::vector<char> meshed(count, 0);
  for (const Triangle& t : triangles)
    for (int a = 0; a < 3; ++a) {  // the edges of a triangle
      const int n = t[a], m = t[(a + 1) % 3];
      if (ofMaterial(n)) meshed[n] = 1;
      if (ofMaterial(n) && ofMaterial(m)) pieces.join(n, m);
    }
  std::vector<int> size(count, 0);
  int largest = -1;
  for (int i = 0; i < count; ++i)
    if (meshed[i] && ++size[pieces.root(i)] > (largest < 0 ? 0 : size[largest]))
      largest = pieces.root(i);
  std::vector<char> body(count, 0);
  if (largest >= 0)
    for (int i = 0; i < count; ++i) body[i] = meshed[i] && pieces.root(i) == largest;
  return body;
}

double frontPosition(const Nodes& nodes, int material, const Vector& origin,
                     const Vector& direction, const std::vector<char>& counted,
                     const Vector& regionMin, const Vector& regionMax) {
  double front = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes.material[i] == material && !(nodes.flags[i] & NodeFlag::isolated) &&
        (counted.empty() || counted[i]) && (nodes.x[i].array() >= regionMin.array()).all() &&
        (nodes.x[i].array() <= regionMax.array()).all())
      front = std::max(front, (nodes.x[i] - origin).dot(direction));
  return front;
}

int functionMaterial(const Dictionary& dict, const FunctionContext& context) {
  const std::string name = dict.get<std::string>("material");
  for (std::size_t m = 0; m < context.materialNames.size(); ++m)
    if (context.materialNames[m] == name) return int(m);
  std::string known;
  for (const auto& n : context.materialNames) known += (known.empty() ? "" : ", ") + n;
  const std::string near = nearestKey(name, context.materialNames);
  dict.error("material", "unknown material '" + name + "'; expected one of the phases of " +
                             "constant/transportProperties: " + known +
                             (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

namespace {
// `particles mainBody | meshed`: whether only the main body counts.
bool readMainBodyOnly(const Dictionary& dict) {
  const std::string particles = dict.getOrDefault<std::string>("particles", "mainBody");
  if (particles != "mainBody" && particles != "meshed")
    dict.error("particles", "expected mainBody or meshed, found '" + particles + "'");
  return particles == "mainBody";
}
}  // namespace

FrontPosition::FrontPosition(const std::string& name, const Dictionary& dict,
                             const FunctionContext& context)
    : material_(functionMaterial(dict, context)),
      mainBodyOnly_(readMainBodyOnly(dict)),
      origin_(dict.getOrDefault<Vector>("origin", Vector::Zero())),
      direction_(dict.getOrDefault<Vector>("direction", Vector(1, 0))),
      file_(
          postProcessingFile(context.caseDir, name, context.startTimeName, "front.dat"),
          {"time", "front"},
          {"Front position of '" + dict.get<std::string>("material") +
           "': max over the particles of its " + std::string(mainBodyOnly_ ? "main body" : "mesh") +
           " of (x - origin).direction [m]"}) {
  dict.checkKeys({"type", "material", "origin", "direction", "region", "particles"});
  if (!(direction_.norm() > 0)) dict.error("direction", "expected a non-zero vector");
  direction_.normalize();
  if (const Dictionary* region = dict.findDict("region")) {
    const BoundingBox box = readBox(*region);
    regionMin_ = box.min;
    regionMax_ = box.max;
  }
}

void FrontPosition::execute(const CaseState& state) {
  const std::vector<char> counted =
      mainBodyOnly_ ? mainBody(state.nodes, state.triangles, material_) : std::vector<char>{};
  last_ =
      frontPosition(state.nodes, material_, origin_, direction_, counted, regionMin_, regionMax_);
  file_.append({state.time, last_});
}

std::string FrontPosition::progress() const {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "front %.4g", last_);
  return buffer;
}

}  // namespace pfem
