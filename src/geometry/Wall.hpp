#pragma once
// Walls: named polylines of fixed nodes, one patch each (doc/theory.md, "Initial state",
// system/blockPfemMeshDict). The fluid never passes them; the solver applies the patch's
// boundary condition on their nodes.
#include <array>
#include <string>
#include <vector>

#include "core/InputError.hpp"
#include "core/Vector.hpp"

namespace pfem {

// The boundary condition of a patch. Only no-slip walls exist so far; the slip law of
// the paper's eq. 4 (`type slip; beta ...; tau0 ...;`) will add its kind and parameters.
enum class PatchType { wall };

struct PatchCondition {
  PatchType type = PatchType::wall;
};

const char* patchTypeName(PatchType type);

struct Wall {
  std::string name;
  PatchCondition condition;
  std::vector<Vector> points;  // the polyline's corners
  bool closed = false;         // closed: the last point connects back to the first
  double spacing = 0.0;        // target node spacing h [m]
  SourceLocation where;        // the wall's sub-dictionary, for error messages
  std::string keyPath;         // "walls/<name>"

  std::size_t segmentCount() const { return closed ? points.size() : points.size() - 1; }
  const Vector& segmentStart(std::size_t i) const { return points[i]; }
  const Vector& segmentEnd(std::size_t i) const { return points[(i + 1) % points.size()]; }
};

struct WallDiscretization {
  std::vector<Vector> nodes;                 // along the polyline, in order
  std::vector<std::array<int, 2>> segments;  // consecutive nodes (indices into nodes)
};

// Splits each polyline segment of length L into ceil(L / h) equal parts (L / h is rounded
// down when within a relative 1e-9 of an integer, so that a length that is a multiple of h
// gives exactly L / h parts despite rounding). Corners are nodes; a closed polyline does
// not repeat its first node.
//
// `throughPoints` are points that must be nodes: a body's vertex on the wall, where its
// side leaves the wall (the waterline on a sloping bank). A segment that holds such a point
// at none of its regular nodes (within 1e-6 h) is cut there, and each piece is split into
// ceil(length / h) equal parts, so that the node spacing stays between h/2 and h except on
// a piece shorter than h. Points farther than 1e-6 h from the wall are ignored.
WallDiscretization discretizeWall(const Wall& wall, const std::vector<Vector>& throughPoints = {});

}  // namespace pfem
