#pragma once
// The unit normal of the walls at each wall node, into the fluid, computed once from the
// wall geometry (the walls never move): the mean of the normals of the wall segments that
// meet at the node, normalized. A segment (a, b) runs along its polyline, and the fluid is
// on its left (the polylines of blockPfemMeshDict run counter-clockwise around the fluid,
// as the tutorials' tanks do), so its normal is the left one, (-(b - a).y, (b - a).x)/|b - a|.
// Kept by node id, so that reordering and removing particles do not touch it. For the
// wall conditions (a slip wall constrains the normal velocity), the particle motion and the
// force on a patch alike.
//
// A node where the walls turn by more than cornerAngle (the normals of two of its segments
// differ by more than that, e.g. a tank's bottom corner) is a corner: no one tangent
// direction exists there, and a slip wall holds the whole velocity of such a node
// (doc/theory.md, "Boundary conditions").
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/CaseState.hpp"

namespace pfem::fem {

class WallNormals {
 public:
  static constexpr double cornerAngleDegrees = 30.0;

  WallNormals() = default;
  // From state.wallSegments and the wall nodes' positions.
  explicit WallNormals(const CaseState& state);

  // The normal of the wall node with persistent id `nodeId`; zero for a node on no segment.
  Vector normal(std::int64_t nodeId) const;
  // Whether the walls turn at the node by more than cornerAngleDegrees (or fold back on
  // themselves, where the normal is zero).
  bool isCorner(std::int64_t nodeId) const;
  // Per node of `nodes` (zero for particles), for WallConditions::constraints.
  std::vector<Vector> ofNodes(const Nodes& nodes) const;

 private:
  struct NodeNormal {
    Vector sum = Vector::Zero();   // of the segments' unit normals, then normalized
    double minCosine = 1.0;        // between the normals of two segments at the node
    std::vector<Vector> segments;  // the unit normals of the segments at the node
  };
  std::unordered_map<std::int64_t, NodeNormal> normals_;
};

}  // namespace pfem::fem
