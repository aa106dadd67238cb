#include "post/CentreOfMass.hpp"

#include <cstdio>
#include <limits>

namespace pfem {

Vector centreOfMass(const Nodes& nodes, const std::vector<Triangle>& triangles, int material) {
  Vector moment = Vector::Zero();
  double area = 0.0;
  for (const Triangle& t : triangles) {
    int particles = 0, ofMaterial = 0;
    for (int v : t) {
      particles += nodes.material[v] >= 0;
      ofMaterial += nodes.material[v] == material;
    }
    if (ofMaterial == 0) continue;
    const double share =
        triangleArea(nodes.x[t[0]], nodes.x[t[1]], nodes.x[t[2]]) * ofMaterial / particles;
    moment += share * (nodes.x[t[0]] + nodes.x[t[1]] + nodes.x[t[2]]) / 3.0;
    area += share;
  }
  if (area <= 0) return Vector::Constant(std::numeric_limits<double>::quiet_NaN());
  return moment / area;
}

CentreOfMass::CentreOfMass(const std::string& name, const Dictionary& dict,
                           const FunctionContext& context)
    : material_(functionMaterial(dict, context)),
      file_(postProcessingFile(context.caseDir, name, context.startTimeName, "centreOfMass.dat"),
            {"time", "x", "y"},
            {"Centroid of '" + dict.get<std::string>("material") + "' over its meshed area [m]"}) {
  dict.checkKeys({"type", "material"});
}

void CentreOfMass::execute(const CaseState& state) {
  last_ = centreOfMass(state.nodes, state.triangles, material_);
  file_.append({state.time, last_.x(), last_.y()});
}

std::string CentreOfMass::progress() const {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "centre (%.4g %.4g)", last_.x(), last_.y());
  return buffer;
}

}  // namespace pfem
