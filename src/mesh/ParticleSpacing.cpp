#include "mesh/ParticleSpacing.hpp"

#include <algorithm>

#include "core/PointGrid.hpp"

namespace pfem {

SpacingReport mergeCloseParticles(CaseState& state, double minDistance) {
  SpacingReport report;
  if (minDistance <= 0) return report;
  Nodes& n = state.nodes;
  double hMax = 0;
  for (double h : n.h) hMax = std::max(hMax, h);
  PointGrid grid;
  grid.build(n.x, minDistance * hMax);
  std::vector<bool> keep(n.size(), true);
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n.isWall(i) || !keep[i]) continue;
    const double reach = minDistance * n.h[i];
    int partner = -1;
    double closest = reach * reach;
    grid.forEachNear(n.x[i], reach, [&](int j) {
      if (j == int(i) || !keep[j]) return;
      const double d = (n.x[j] - n.x[i]).squaredNorm();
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
    const std::size_t j = std::size_t(partner);
    n.x[j] = 0.5 * (n.x[i] + n.x[j]);
    n.u[j] = 0.5 * (n.u[i] + n.u[j]);
    n.p[j] = 0.5 * (n.p[i] + n.p[j]);
    if (!n.elasticStress.empty())
      for (int k = 0; k < 3; ++k)
        n.elasticStress[j][k] = 0.5 * (n.elasticStress[i][k] + n.elasticStress[j][k]);
    ++report.merged;
  }
  if (report.merged + report.removedAtWalls > 0) removeNodes(state, keep);
  return report;
}

}  // namespace pfem
