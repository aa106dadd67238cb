#pragma once
// The scene of system/blockPfemMeshDict: walls and bodies, read, checked, and turned into
// the initial nodes (wall nodes first, then particles).
//
//   H 0.1;                   // any other top-level value: a variable for $H
//   spacing 0.0035;          // default h [m] for the walls and bodies that give none
//   alpha   1.3;             // optional: initial mesh (system/pfemSolution remeshing/alpha wins)
//   walls
//   {
//       tank { type wall; points ((0 0.2) (0 0) (0.4 0) (0.4 0.2)); closed no; spacing 0.0035; }
//   }
//   bodies
//   {
//       column { material water; shape box; min (0 0); max (0.05 $H); U (0 0); spacing 0.0035; }
//       slide  { material landslide; shape polygon; points ((0 0) (1 0) (0 1)); }
//   }
#include <optional>
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "geometry/Body.hpp"
#include "geometry/Wall.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

// A body's vertex or side closer than this fraction of its spacing h to a wall counts as on
// the wall: far below what particles at spacing h resolve (the wall guard keeps particles
// 0.05 h off walls), and far above the rounding of coordinates written to a few digits.
inline constexpr double onWallTolerance = 0.01;

struct Scene {
  std::optional<double> alpha;  // the dictionary's `alpha`, if given
  std::vector<Wall> walls;      // in file order: patch index = position
  std::vector<Body> bodies;     // in file order

  // Reads and checks every entry on its own: unknown keys, spacing > 0, known wall types
  // and materials (`materialNames`, from constant/transportProperties), boxes with
  // min < max, polygons that are simple and have an area. InputError on the first problem.
  // A body's vertices within onWallTolerance h of a wall are then put on the wall.
  static Scene read(const Dictionary& dict, const std::vector<std::string>& materialNames);

  // Checks how the pieces sit together: no two bodies share area (touching is fine) and
  // no wall cuts through a body by more than onWallTolerance h. InputError naming both
  // offenders.
  void checkArrangement() const;
};

// A box of a dictionary, `{ min (x0 y0); max (x1 y1); }` (a function's region, the solver's
// domain): InputError for another key, or at `max` unless it is above min in every direction.
BoundingBox readBox(const Dictionary& dict);

struct PlacedNodes {
  std::vector<std::size_t> wallNodesPerPatch;  // nodes owned by each wall
  std::vector<std::size_t> particlesPerBody;
};

// Fills state.nodes with the wall nodes (wall by wall, with a node at every body vertex on
// a wall; a node where two walls meet is made once and belongs to the first wall) and then
// the particles (body by body, see fillBody; a body keeps h/2 away from the bodies before
// it, so particles on a shared side are made once), numbered 0..N-1 in that order. Sets
// state.wallSegments and the material and patch names. InputError for a body in which no particle
// fits.
PlacedNodes placeNodes(const Scene& scene, const std::vector<std::string>& materialNames,
                       CaseState& state);

}  // namespace pfem
