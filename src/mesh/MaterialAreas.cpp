#include "mesh/MaterialAreas.hpp"

namespace pfem {

std::vector<double> materialAreas(const Nodes& nodes, const std::vector<Triangle>& triangles) {
  std::vector<double> area(nodes.materialNames.size(), 0.0);
  for (const Triangle& t : triangles) {
    const Vector e1 = nodes.x[t[1]] - nodes.x[t[0]];
    const Vector e2 = nodes.x[t[2]] - nodes.x[t[0]];
    const double a = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
    int particles = 0;
    for (int k = 0; k < 3; ++k) particles += nodes.material[t[k]] >= 0;
    if (particles == 0) continue;
    for (int k = 0; k < 3; ++k)
      if (nodes.material[t[k]] >= 0) area[nodes.material[t[k]]] += a / particles;
  }
  return area;
}

}  // namespace pfem
