#include "core/CaseState.hpp"

#include <stdexcept>

namespace pfem {

namespace {
template <std::size_t N>
void renumber(std::vector<std::array<int, N>>& cells, const std::vector<int>& newIndex) {
  std::size_t kept = 0;
  for (const auto& c : cells) {
    std::array<int, N> r;
    bool ok = true;
    for (std::size_t k = 0; k < N; ++k) {
      r[k] = newIndex[c[k]];
      ok = ok && r[k] >= 0;
    }
    if (ok) cells[kept++] = r;
  }
  cells.resize(kept);
}

template <class T>
void permute(std::vector<T>& a, const std::vector<int>& order) {
  if (a.empty()) return;
  std::vector<T> b(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}
}  // namespace

void removeNodes(CaseState& state, const std::vector<bool>& keep) {
  state.meshedPositions.clear();
  std::vector<int> newIndex(keep.size(), -1);
  int next = 0;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) newIndex[i] = next++;
  state.nodes.compact(keep);
  renumber(state.triangles, newIndex);
  renumber(state.wallSegments, newIndex);
}

void reorderNodes(CaseState& state, const std::vector<int>& order) {
  state.meshedPositions.clear();
  Nodes& n = state.nodes;
  if (order.size() != n.size()) throw std::logic_error("reorderNodes: order has the wrong size");
  std::vector<int> newIndex(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = int(k);
  permute(n.x, order);
  permute(n.u, order);
  permute(n.p, order);
  permute(n.h, order);
  permute(n.id, order);
  permute(n.material, order);
  permute(n.patch, order);
  permute(n.flags, order);
  permute(n.elasticStress, order);
  renumber(state.triangles, newIndex);
  renumber(state.wallSegments, newIndex);
}

}  // namespace pfem
