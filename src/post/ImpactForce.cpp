#include "post/ImpactForce.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pfem {

namespace {

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

}  // namespace

WallForce forceOnWall(const CaseState& state, const std::vector<double>& elementViscosity,
                      const std::function<bool(std::size_t segment)>& selected) {
  const Nodes& nodes = state.nodes;
  if (elementViscosity.size() != state.triangles.size())
    throw std::logic_error("forceOnWall: " + std::to_string(elementViscosity.size()) +
                           " viscosities for " + std::to_string(state.triangles.size()) +
                           " triangles");
  std::unordered_map<std::uint64_t, std::size_t> wanted;
  for (std::size_t s = 0; s < state.wallSegments.size(); ++s)
    if (selected(s)) wanted.emplace(edgeKey(state.wallSegments[s][0], state.wallSegments[s][1]), s);

  WallForce result;
  Vector normalSum = Vector::Zero();
  for (std::size_t e = 0; e < state.triangles.size(); ++e) {
    const Triangle& t = state.triangles[e];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (!nodes.isWall(a) || !nodes.isWall(b)) continue;
      if (!wanted.count(edgeKey(a, b))) continue;
      // Counter-clockwise triangle: the outward normal of edge a -> b is its right side.
      const Vector edge = nodes.x[b] - nodes.x[a];
      const double length = edge.norm();
      if (!(length > 0)) continue;
      const Vector normal(edge.y() / length, -edge.x() / length);
      // tau = 2 eta D(u) of the triangle, from its shape-function gradients.
      const Vector &xa = nodes.x[a], &xb = nodes.x[b], &xc = nodes.x[c];
      const double twiceArea = (xb - xa).x() * (xc - xa).y() - (xb - xa).y() * (xc - xa).x();
      Tensor gradient = Tensor::Zero();  // grad u, (i, j) = d u_i / d x_j
      for (int m = 0; m < 3; ++m) {
        const Vector& p = nodes.x[t[(m + 1) % 3]];
        const Vector& q = nodes.x[t[(m + 2) % 3]];
        const Vector shapeGradient(p.y() - q.y(), q.x() - p.x());  // times 1 / twiceArea
        gradient += nodes.u[t[m]] * shapeGradient.transpose() / twiceArea;
      }
      const Tensor tau = elementViscosity[e] * (gradient + gradient.transpose());
      const Vector pressureForce = 0.5 * (nodes.p[a] + nodes.p[b]) * length * normal;
      const Vector viscousForce = -length * (tau * normal);
      result.pressure += pressureForce;
      result.viscous += viscousForce;
      result.wettedLength += length;
      normalSum += length * normal;
    }
  }
  result.total = result.pressure + result.viscous;
  if (normalSum.norm() > 0) result.normal = normalSum.normalized();
  return result;
}

}  // namespace pfem
