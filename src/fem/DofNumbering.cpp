#include "fem/DofNumbering.hpp"

#include <stdexcept>
#include <string>

namespace pfem::fem {

DofNumbering::DofNumbering(const Nodes& nodes, const std::vector<Triangle>& triangles)
    : dofs_(nodes.size()), active_(nodes.size(), 0) {
  const int nodeCount = static_cast<int>(nodes.size());
  for (const Triangle& t : triangles)
    for (int node : t) {
      if (node < 0 || node >= nodeCount)
        throw std::logic_error("DofNumbering: triangle node " + std::to_string(node) +
                               " outside [0, " + std::to_string(nodeCount) + ")");
      active_[node] = 1;
    }
  int next = 0;
  for (std::size_t node = 0; node < nodes.size(); ++node) {
    dofs_[node].fill(-1);
    if (!active_[node]) continue;
    ++activeNodes_;
    const bool wall = nodes.flags[node] & NodeFlag::wall;
    const bool freeSurface = !wall && (nodes.flags[node] & NodeFlag::freeSurface);
    for (int i = 0; i < dim; ++i)
      if (!wall) dofs_[node][i] = next++;
    if (!freeSurface) dofs_[node][pressureComponent] = next++;
  }
  size_ = next;
}

}  // namespace pfem::fem
