#pragma once
// The force of the flow on a wall: what a protection wall, a dam or a flume's obstruction
// must carry. For each wall segment that is an edge of a mesh triangle (a wetted segment),
// the triangle's stress sigma = -p I + tau, tau = 2 eta D(u), acts on the wall through the
// segment: the force on the wall is
//
//     F = - ∫ sigma n ds = ∫ (p n - tau n) ds,   n the segment's normal out of the fluid,
//
// with p linear along the segment (its two nodes' values, integrated exactly) and tau
// constant on the triangle (P1 velocity). This is the stress of the discrete solution
// itself: for water at rest it gives the hydrostatic force exactly, and it needs only what a
// time folder holds (positions, u, p, the mesh), so the solver's function object and the
// utility on written folders compute the same number. Per unit out-of-plane width [N/m].
#include <functional>
#include <vector>

#include "core/CaseState.hpp"

namespace pfem {

struct WallForce {
  Vector total = Vector::Zero();     // on the selected segments [N/m]
  Vector pressure = Vector::Zero();  // its part from p
  Vector viscous = Vector::Zero();   // its part from tau
  double wettedLength = 0.0;         // of the selected segments that touch the fluid [m]
  Vector normal = Vector::Zero();    // the selected segments' mean normal out of the fluid
                                     // (length-weighted, unit; zero when none is wetted)
};

// Sums over the wall segments (indices into state.wallSegments) for which `selected` is
// true. elementViscosity: eta of each triangle of state.triangles [Pa s].
WallForce forceOnWall(const CaseState& state, const std::vector<double>& elementViscosity,
                      const std::function<bool(std::size_t segment)>& selected);

}  // namespace pfem
