#include "mesh/MaterialAreas.hpp"

namespace pfem {

std::vector<double> materialAreas(const Nodes& nodes, const std::vector<Triangle>& triangles) {
  std::vector<double> area(nodes.materialNames.size(), 0.0);
  for (const Triangle& t : triangles) {
    const double a = triangleArea(nodes.x[t[0]], nodes.x[t[1]], nodes.x[t[2]]);
    int particles = 0;
    for (int k = 0; k < 3; ++k) particles += nodes.material[t[k]] >= 0;
    if (particles == 0) continue;
    for (int k = 0; k < 3; ++k)
      if (nodes.material[t[k]] >= 0) area[nodes.material[t[k]]] += a / particles;
  }
  return area;
}

}  // namespace pfem
