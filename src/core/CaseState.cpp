#include "core/CaseState.hpp"

#include <algorithm>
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
  if (order.size() != state.nodes.size())
    throw std::logic_error("reorderNodes: order has the wrong size");
  std::vector<int> newIndex(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = int(k);
  state.nodes.permute(order);
  renumber(state.triangles, newIndex);
  renumber(state.wallSegments, newIndex);
}

void triangleIncidence(std::size_t nodeCount, const std::vector<Triangle>& triangles,
                       std::vector<int>& start, std::vector<int>& incident) {
  start.assign(nodeCount + 1, 0);
  for (const Triangle& t : triangles)
    for (int v : t) ++start[v + 1];
  for (std::size_t i = 0; i < nodeCount; ++i) start[i + 1] += start[i];
  incident.resize(start[nodeCount]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t]) incident[fill[v]++] = int(t);
}

void meshNeighbours(const std::vector<Triangle>& triangles, const std::vector<int>& incidentStart,
                    const std::vector<int>& incident, std::vector<int>& start,
                    std::vector<int>& neighbours) {
  const std::size_t nodeCount = incidentStart.size() - 1;
  // Each neighbour taken once (a stamp per node), then the short list sorted.
  start.assign(nodeCount + 1, 0);
  neighbours.clear();
  neighbours.reserve(incident.size() * 3);
  std::vector<int> stamp(nodeCount, -1);
  for (std::size_t n = 0; n < nodeCount; ++n) {
    const std::size_t first = neighbours.size();
    for (int q = incidentStart[n]; q < incidentStart[n + 1]; ++q)
      for (int b : triangles[incident[q]])
        if (stamp[b] != static_cast<int>(n)) {
          stamp[b] = static_cast<int>(n);
          neighbours.push_back(b);
        }
    std::sort(neighbours.begin() + static_cast<long>(first), neighbours.end());
    start[n + 1] = static_cast<int>(neighbours.size());
  }
}

}  // namespace pfem
