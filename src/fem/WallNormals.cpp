#include "fem/WallNormals.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pfem::fem {

WallNormals::WallNormals(const CaseState& state) {
  const Nodes& nodes = state.nodes;
  for (const Segment& s : state.wallSegments) {
    const Vector along = nodes.x[s[1]] - nodes.x[s[0]];
    const double length = along.norm();
    if (!(length > 0)) continue;
    const Vector left(-along.y() / length, along.x() / length);
    for (int end : s) {
      NodeNormal& n = normals_[nodes.id[end]];
      n.sum += left;
      for (const Vector& other : n.segments) n.minCosine = std::min(n.minCosine, other.dot(left));
      n.segments.push_back(left);
    }
  }
  // At a corner the mean of the two sides; where they cancel (a wall folded back on
  // itself) no normal.
  for (auto& [id, n] : normals_) {
    const double norm = n.sum.norm();
    n.sum = norm > 1e-12 ? Vector(n.sum / norm) : Vector::Zero();
    n.segments.clear();
    n.segments.shrink_to_fit();
  }
}

Vector WallNormals::normal(std::int64_t nodeId) const {
  const auto it = normals_.find(nodeId);
  return it == normals_.end() ? Vector::Zero() : it->second.sum;
}

bool WallNormals::isCorner(std::int64_t nodeId) const {
  static const double cosine = std::cos(cornerAngleDegrees * std::numbers::pi / 180.0);
  const auto it = normals_.find(nodeId);
  return it != normals_.end() &&
         (it->second.minCosine < cosine || it->second.sum == Vector::Zero());
}

std::vector<Vector> WallNormals::ofNodes(const Nodes& nodes) const {
  std::vector<Vector> result(nodes.size(), Vector::Zero());
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (nodes.isWall(n)) result[n] = normal(nodes.id[n]);
  return result;
}

}  // namespace pfem::fem
