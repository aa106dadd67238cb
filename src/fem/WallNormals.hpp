#pragma once
// The unit normal of the walls at each wall node, into the fluid, computed once from the
// wall geometry (the walls never move): the mean of the normals of the wall segments that
// meet at the node, normalized. A segment (a, b) runs along its polyline, and the fluid is
// on its left (the polylines of blockPfemMeshDict run counter-clockwise around the fluid,
// as the tutorials' tanks do), so its normal is the left one, (-(b - a).y, (b - a).x)/|b - a|.
// Kept by node id, so that reordering and removing particles do not touch it. For the
// wall conditions (a slip wall constrains the normal velocity), the particle motion and the
// force on a patch alike.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/CaseState.hpp"

namespace pfem::fem {

class WallNormals {
 public:
  WallNormals() = default;
  // From state.wallSegments and the wall nodes' positions.
  explicit WallNormals(const CaseState& state);

  // The normal of the wall node with persistent id `nodeId`; zero for a node on no segment.
  Vector normal(std::int64_t nodeId) const;
  // Per node of `nodes` (zero for particles), for WallConditions::constraints.
  std::vector<Vector> ofNodes(const Nodes& nodes) const;

 private:
  std::unordered_map<std::int64_t, Vector> normals_;
};

}  // namespace pfem::fem
