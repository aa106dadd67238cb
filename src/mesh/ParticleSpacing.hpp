#pragma once
// Keeps the particles from clustering. PFEM particles follow a piecewise-linear velocity
// field, and in a straining flow two of them can drift together until the triangles they
// share degenerate (and a step fails however short it is). Before each remesh a particle
// closer than minDistance h to another particle is merged with it (at the midpoint, with
// the mean velocity and pressure: mass and momentum are kept to first order), and one
// closer than minDistance h to a wall node is removed (the wall node takes its place in
// the mesh).
#include <cstddef>

#include "core/CaseState.hpp"

namespace pfem {

struct SpacingReport {
  std::size_t merged = 0;         // particle pairs merged into one
  std::size_t removedAtWalls = 0;  // particles removed next to a wall node
};

SpacingReport mergeCloseParticles(CaseState& state, double minDistance);

}  // namespace pfem
