#include "fem/DofNumbering.hpp"

#include <stdexcept>
#include <string>

namespace pfem::fem {

DofNumbering::DofNumbering(const std::vector<NodeConstraint>& constraints,
                           const std::vector<Triangle>& triangles)
    : dofs_(constraints.size()), active_(constraints.size(), 0) {
  const int nodeCount = static_cast<int>(constraints.size());
  for (const Triangle& t : triangles)
    for (int node : t) {
      if (node < 0 || node >= nodeCount)
        throw std::logic_error("DofNumbering: triangle node " + std::to_string(node) +
                               " outside [0, " + std::to_string(nodeCount) + ")");
      active_[node] = 1;
    }
  int next = 0;
  for (std::size_t node = 0; node < constraints.size(); ++node) {
    dofs_[node].fill(-1);
    if (!active_[node]) continue;
    ++activeNodes_;
    for (int c = 0; c < dofsPerNode; ++c)
      if (!constraints[node].isFixed(c)) dofs_[node][c] = next++;
  }
  size_ = next;
  for (std::size_t node = 0; node < constraints.size(); ++node)
    if (constraints[node].isRotated()) {
      if (normals_.empty()) normals_.assign(constraints.size(), Vector::Zero());
      normals_[node] = constraints[node].normal;
    }
}

}  // namespace pfem::fem
