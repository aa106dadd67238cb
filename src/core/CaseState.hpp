#pragma once
// Everything one time folder holds: enough for ParaView and for an exact restart.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/Nodes.hpp"

namespace pfem {

using Triangle = std::array<int, 3>;  // node indices, counter-clockwise
using Segment = std::array<int, 2>;   // node indices

struct CaseState {
  double time = 0.0;
  std::int64_t timeIndex = 0;  // number of steps taken since the case began
  Nodes nodes;
  std::vector<Triangle> triangles;    // the current mesh (alpha shape)
  std::vector<Segment> wallSegments;  // the wall polylines, as pairs of wall nodes
  // Solver state that a restart needs to continue exactly as a straight run would
  // (e.g. "deltaT", "stepsSinceRemesh"). Written as VTK field data.
  std::map<std::string, double> solverState;
  // Where each node was when `triangles` were made (the remeshing criterion measures
  // distortion and new contacts from there); empty when unknown. Written as point data
  // "meshedX" when given. removeNodes and reorderNodes empty it: the mesh is then stale.
  std::vector<Vector> meshedPositions;
};

}  // namespace pfem

namespace pfem {

// Removes the nodes whose keep[i] is false, renumbering triangles and wall segments
// (triangles and segments that lose a node are dropped).
void removeNodes(CaseState& state, const std::vector<bool>& keep);

// Applies a new node order (order[k] = old index of the node that becomes k) to the
// nodes, triangles and wall segments.
void reorderNodes(CaseState& state, const std::vector<int>& order);

// Node -> triangle incidence in compressed rows: the triangles of node i are
// incident[start[i] .. start[i+1]), in increasing order.
void triangleIncidence(std::size_t nodeCount, const std::vector<Triangle>& triangles,
                       std::vector<int>& start, std::vector<int>& incident);

// The nodes that share a triangle with node i (i itself included), sorted, in compressed
// rows: neighbours[start[i] .. start[i+1]), from the incidence triangleIncidence() gives.
// A node in no triangle has none.
void meshNeighbours(const std::vector<Triangle>& triangles, const std::vector<int>& incidentStart,
                    const std::vector<int>& incident, std::vector<int>& start,
                    std::vector<int>& neighbours);

}  // namespace pfem
