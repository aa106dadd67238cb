#pragma once
// A fluid block on a square lattice in a tank (bottom and side walls), meshed by hand
// without CGAL: the fixed meshes of the verification tests (hydrostatic column, moving
// patches) and of the linear-solver benchmark (damBreak-sized systems).
//
// Wall nodes sit on the lattice at y = 0 (0 <= x <= tankWidth) and on x = 0 and
// x = tankWidth up to wallHeight; particles at (i h, j h), 1 <= i <= columns,
// 1 <= j <= rows. Every lattice cell whose four corners are nodes is split into two
// triangles (diagonals alternate, so the mesh has no preferred direction) unless both are
// made of wall nodes only. Particles on an edge of one triangle only get the freeSurface
// flag, as the mesher would set it.
#include <cstdint>

#include "core/CaseState.hpp"

namespace pfem {

struct LatticeTankOptions {
  int columns = 4;         // particle columns: the fluid is columns * spacing wide
  int rows = 4;            // particle rows: the fluid is rows * spacing high
  double spacing = 0.1;    // h
  int tankColumns = 5;     // tank width in lattice cells (>= columns + 1)
  int wallRows = 4;        // side walls reach wallRows * spacing
  double jitter = 0.0;     // interior particles moved by up to jitter * h in x and y (< 0.25)
  std::uint32_t seed = 1;  // of the jitter
  Vector velocity = Vector::Zero();  // initial velocity of the particles
};

// std::invalid_argument on inconsistent options.
CaseState makeLatticeTank(const LatticeTankOptions& options);

}  // namespace pfem
