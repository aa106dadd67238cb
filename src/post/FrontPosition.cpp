#include "post/FrontPosition.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace pfem {

double frontPosition(const Nodes& nodes, int material, const Vector& origin,
                     const Vector& direction, const Vector& regionMin, const Vector& regionMax) {
  double front = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes.material[i] == material && !(nodes.flags[i] & NodeFlag::isolated) &&
        (nodes.x[i].array() >= regionMin.array()).all() &&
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
  dict.error("material", "unknown material '" + name + "'; the phases are: " + known);
}

FrontPosition::FrontPosition(const std::string& name, const Dictionary& dict,
                             const FunctionContext& context)
    : material_(functionMaterial(dict, context)),
      origin_(dict.getOrDefault<Vector>("origin", Vector::Zero())),
      direction_(dict.getOrDefault<Vector>("direction", Vector(1, 0))),
      file_(postProcessingFile(context.caseDir, name, context.startTimeName, "front.dat"),
            {"time", "front"},
            {"Front position of '" + dict.get<std::string>("material") +
             "': max over meshed particles of (x - origin).direction [m]"}) {
  dict.checkKeys({"type", "material", "origin", "direction", "region"});
  if (!(direction_.norm() > 0)) dict.error("direction", "expected a non-zero vector");
  direction_.normalize();
  if (const Dictionary* region = dict.findDict("region")) {
    region->checkKeys({"min", "max"});
    regionMin_ = region->get<Vector>("min");
    regionMax_ = region->get<Vector>("max");
    if (!(regionMax_.array() > regionMin_.array()).all())
      region->error("max", "expected max above min in every direction");
  }
}

void FrontPosition::execute(const CaseState& state) {
  last_ = frontPosition(state.nodes, material_, origin_, direction_, regionMin_, regionMax_);
  file_.append({state.time, last_});
}

std::string FrontPosition::progress() const {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "front %.4g", last_);
  return buffer;
}

}  // namespace pfem
