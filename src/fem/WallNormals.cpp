#include "fem/WallNormals.hpp"

namespace pfem::fem {

WallNormals::WallNormals(const CaseState& state) {
  const Nodes& nodes = state.nodes;
  for (const Segment& s : state.wallSegments) {
    const Vector along = nodes.x[s[1]] - nodes.x[s[0]];
    const double length = along.norm();
    if (!(length > 0)) continue;
    const Vector left(-along.y() / length, along.x() / length);
    for (int end : s) {
      auto [it, added] = normals_.try_emplace(nodes.id[end], Vector::Zero());
      it->second += left;
    }
  }
  // At a corner the mean of the two sides; where they cancel (a wall folded back on
  // itself) no normal.
  for (auto& [id, n] : normals_) {
    const double norm = n.norm();
    n = norm > 1e-12 ? Vector(n / norm) : Vector::Zero();
  }
}

Vector WallNormals::normal(std::int64_t nodeId) const {
  const auto it = normals_.find(nodeId);
  return it == normals_.end() ? Vector::Zero() : it->second;
}

std::vector<Vector> WallNormals::ofNodes(const Nodes& nodes) const {
  std::vector<Vector> result(nodes.size(), Vector::Zero());
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (nodes.isWall(n)) result[n] = normal(nodes.id[n]);
  return result;
}

}  // namespace pfem::fem
