#pragma once
// Keeps the particles from clustering. PFEM particles follow a piecewise-linear velocity
// field, and in a straining flow two of them can drift together until the triangles they
// share degenerate (and a step fails however short it is). Before each remesh a particle
// closer than minDistance h to another particle is merged with it (at the midpoint, with
// the mean velocity and pressure: mass and momentum are kept to first order), and one
// closer than min(minDistance, boundaryMergeDistance) h to a wall node is removed (the
// wall node takes its place in the mesh). A pair with a free-surface particle merges only
// within that shorter reach too.
#include <cstddef>

#include "core/CaseState.hpp"

namespace pfem {

struct SpacingReport {
  std::size_t merged = 0;          // particle pairs merged into one
  std::size_t removedAtWalls = 0;  // particles removed next to a wall node
};

// The reach, as a fraction of h, beyond which the boundary is left alone whatever the merge
// distance: a particle is removed beside a wall node, or merged with a free-surface
// particle, only within it. The particle motion holds particles `walls { clearance }`
// (0.15) h off the wall segments, and a larger reach removed those it held as they slid
// past a wall node (5-10 per damBreak run at a/32 with minDistance 0.3, none with 0.1). A
// merged pair of surface particles moves the surface onto their chord and thins it until
// the alpha shape drops triangles: lituyaBay at 16 m without the volume correction lost
// 28-33% of its water with surface pairs merged at 0.3 h (3.8% at 0.1 h).
inline constexpr double boundaryMergeDistance = 0.1;

SpacingReport mergeCloseParticles(CaseState& state, double minDistance);

// The other half of keeping the spacing: in a stretching flow the particles drift apart
// until the alpha shape rejects the triangles between them and the fluid loses volume
// (holes open inside it, the front tears). After a mesh is made, every edge of a kept
// triangle longer than maxEdgeLength h (h the mean of its two nodes) that is not a wall
// edge gets a new particle at its midpoint, with velocity, pressure and elastic stress
// interpolated along the edge and the material of its particle end (of the first when both
// are particles). The caller then meshes again. Returns how many particles were added.
std::size_t insertParticlesOnLongEdges(CaseState& state, double maxEdgeLength);

}  // namespace pfem
