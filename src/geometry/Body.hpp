#pragma once
// Bodies: regions of one material filled with particles at spacing h (DESIGN.md
// section 2, system/blockPfemMeshDict).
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

// Particles filling `region` on a square lattice of spacing h.
//
// The lattice points are x0 + (i h, j h), i, j >= 0, anchored at the region's bounding-box
// minimum corner x0. A point is kept if it lies inside the region or on its boundary
// (within 1e-9 h) and at a distance >= h/2 (less a relative 1e-9) from every segment of
// `keepAwayFrom` (the walls, and the bodies filled before this one).
//
// Why points on the boundary are kept: the alpha shape of the particles is what the
// solver sees as the body. With particles on the free sides of a box whose sides are
// multiples of h, the mesh of particles and wall nodes covers the box itself, not a box
// shrunk by h/2 on each free side; the only extra area is one half-cell triangle (h^2/2)
// where a free side meets a wall beyond the body's corner. Where the body rests on a wall
// its boundary particles would sit on the wall nodes, so the h/2 rule drops them and the
// wall nodes take their place: a box of width w and height H in a wall corner gets exactly
// (w/h)(H/h) particles and its mesh covers w H (plus those half cells).
std::vector<Vector> fillWithLattice(const Polygon& region, double spacing,
                                    const std::vector<LineSegment>& keepAwayFrom);

}  // namespace pfem
