#pragma once
// Bodies: regions of one material filled with particles at spacing h (doc/theory.md,
// "Initial state"; system/blockPfemMeshDict).
#include <array>
#include <string>
#include <vector>

#include "core/InputError.hpp"
#include "geometry/Polygon.hpp"

namespace pfem {

enum class BodyShape { box, polygon };

struct Body {
  std::string name;
  std::string material;    // phase name from constant/transportProperties
  int materialIndex = -1;  // its index in TransportProperties::materials
  BodyShape shape = BodyShape::box;
  Polygon boundary;                  // counter-clockwise; a box is its 4 corners
  double spacing = 0.0;              // particle spacing h [m]
  Vector velocity = Vector::Zero();  // initial velocity U [m/s]
  SourceLocation where;              // the body's sub-dictionary, for error messages
  std::string keyPath;               // "bodies/<name>"

  double area() const { return polygonArea(boundary); }
};

using LineSegment = std::array<Vector, 2>;

// Particles filling `region` at spacing h, in three parts:
//
//  - where the region's boundary runs along a wall (a segment of `walls`, collinear with
//    the side to within 1e-6 h) the wall's nodes are its boundary: no particle there;
//    likewise along a side of an earlier body (`earlierBodies`), whose particles are there;
//  - the rest of the boundary (its free sides) carries particles at equal spacing of at
//    most h, its free corners included, so that the alpha shape of the particles covers the
//    region itself and a free surface starts flat where the region's side is flat;
//  - inside, the square lattice x0 + (i h, j h), i, j >= 0, anchored at the region's
//    bounding-box minimum corner x0, keeping at least h/2 (less a relative 1e-9) from the
//    region's boundary, from every wall and from every earlier body.
//
// Why a lattice inside and a layer on the boundary: a lattice alone follows a sloping or
// curved side only to within h, leaving notches and slivers along it that the alpha shape
// opens into holes (particles inside the water flagged free surface, where p = 0 is then
// imposed: water at rest is stirred). With the boundary's own layer the gap between it and
// the lattice is between h/2 and about 1.2 h everywhere, which the alpha shape keeps.
// Where the region is a box whose sides are multiples of h in a corner of walls on the
// lattice, both rules give the same points (a free side's particles are lattice points, and
// are then given the lattice's own coordinates), so the lattice cases are unchanged: a box
// of width w and height H in a wall corner gets exactly (w/h)(H/h) particles.
//
// A free side's particle closer than h/4 to a wall is left out (a side that meets a wall at
// a sharp angle would otherwise put one in a sliver against the wall nodes).
// The particles come in the lattice's row order, then those of the boundary layer that are
// not lattice points.
std::vector<Vector> fillBody(const Polygon& region, double spacing,
                             const std::vector<LineSegment>& walls,
                             const std::vector<LineSegment>& earlierBodies);

}  // namespace pfem
