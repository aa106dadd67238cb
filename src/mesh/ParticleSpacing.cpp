#include "mesh/ParticleSpacing.hpp"

#include <algorithm>
#include <utility>

#include "core/PointGrid.hpp"

namespace pfem {

SpacingReport mergeCloseParticles(CaseState& state, double minDistance) {
  SpacingReport report;
  if (minDistance <= 0) return report;
  Nodes& n = state.nodes;
  double hMax = 0;
  for (double h : n.h) hMax = std::max(hMax, h);
  // Cells of about one spacing: a grid as fine as the (short) reach would cost more to
  // build than the queries it saves.
  PointGrid grid;
  grid.build(n.x, hMax);
  std::vector<bool> keep(n.size(), true);
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n.isWall(i) || !keep[i]) continue;
    const double reach = minDistance * n.h[i];
    const double boundaryReach = std::min(minDistance, boundaryMergeDistance) * n.h[i];
    const bool onSurface = n.flags[i] & NodeFlag::freeSurface;
    int partner = -1;
    double closest = reach * reach;
    grid.forEachNear(n.x[i], reach, [&](int j) {
      if (j == int(i) || !keep[j]) return;
      const double d = (n.x[j] - n.x[i]).squaredNorm();
      const bool boundaryPair = onSurface || n.isWall(j) || (n.flags[j] & NodeFlag::freeSurface);
      if (boundaryPair && d >= boundaryReach * boundaryReach) return;
      if (d < closest) closest = d, partner = j;
    });
    if (partner < 0) continue;
    keep[i] = false;
    if (n.isWall(partner)) {
      ++report.removedAtWalls;
      continue;
    }
    // The partner (a later or earlier particle) becomes the merged particle. Which one
    // survives depends only on the node order, so reruns and restarts agree.
    n.merge(i, std::size_t(partner));  // position, velocity, pressure, history: the means
    ++report.merged;
  }
  if (report.merged + report.removedAtWalls > 0) removeNodes(state, keep);
  return report;
}

std::size_t insertParticlesOnLongEdges(CaseState& state, double maxEdgeLength) {
  if (maxEdgeLength <= 0) return 0;
  Nodes& n = state.nodes;
  // Long edges, each listed once per triangle that holds it: an edge listed twice is
  // inside the fluid. Boundary edges get no particle: one there would let the alpha shape
  // grow into the air beside it.
  std::vector<std::pair<int, int>> listed;
  for (const Triangle& t : state.triangles)
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      if (n.isWall(a) && n.isWall(b)) continue;
      // Not next to the free surface either: a particle there lets the alpha shape
      // bridge dents of the surface that it rejected before (a volume gain).
      if ((n.flags[a] | n.flags[b] | n.flags[t[(k + 2) % 3]]) & NodeFlag::freeSurface) continue;
      const double limit = maxEdgeLength * 0.5 * (n.h[a] + n.h[b]);
      if ((n.x[a] - n.x[b]).squaredNorm() <= limit * limit) continue;
      if (a > b) std::swap(a, b);
      listed.emplace_back(a, b);
    }
  std::sort(listed.begin(), listed.end());
  std::vector<std::pair<int, int>> edges;
  for (std::size_t k = 0; k + 1 < listed.size(); ++k)
    if (listed[k] == listed[k + 1]) edges.push_back(listed[k++]);
  if (edges.empty()) return 0;
  std::int64_t nextId = 0;
  for (std::int64_t id : n.id) nextId = std::max(nextId, id + 1);
  for (const auto& [a, b] : edges) {
    const int owner = n.isWall(a) ? b : a;  // the particle end gives the material
    n.insertBetween(a, b, owner, nextId++);
  }
  return edges.size();
}

}  // namespace pfem
