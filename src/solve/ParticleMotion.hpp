#pragma once
// Moving the particles at the end of a step (doc/theory.md, "Particle motion"):
// x^{n+1} = x^n + dt u^{n+1}. No particle ends a step inside or behind a wall: a
// particle whose path crosses a wall segment is stopped on the fluid side (the side it
// came from) and loses its velocity into the wall; one that ends closer than
// clearance h to a wall is pushed back to that distance. Particles leaving the domain box
// are removed and counted.
#include <optional>
#include <vector>

#include "core/CaseState.hpp"
#include "core/PointGrid.hpp"
#include "solve/PfemSolutionControls.hpp"

namespace pfem {

struct MotionReport {
  std::size_t wallCorrections = 0;  // particles stopped at or pushed off a wall
  std::size_t removed = 0;          // particles that left the domain
  // Their volume per material, h^2 each (the area a particle of the lattice stands for):
  // empty when none left.
  std::vector<double> removedVolume;
};

class ParticleMotion {
 public:
  // The wall segments and domain are taken from the state (wall nodes never move).
  ParticleMotion(const CaseState& state, double clearance, std::optional<DomainBox> domain);

  MotionReport move(CaseState& state, double dt);
  const DomainBox& domain() const { return domain_; }

  // The domain when pfemSolution gives none: the walls' bounding box (the nodes' when there
  // are no walls) grown on every side by a quarter of its size there, or by a sixteenth of
  // its largest size where that is more (a flat bed has no height of its own).
  static DomainBox defaultDomain(const CaseState& state);

 private:
  void buildWallIndex(const CaseState& state);
  bool keepOffWalls(Vector& x, const Vector& from, Vector& u, double h) const;

  double clearance_;
  DomainBox domain_;
  std::vector<std::array<Vector, 2>> walls_;  // segment end points
  PointGrid wallGrid_;                        // over segment midpoints
  double wallReach_ = 0.0;                    // half the longest segment
};

}  // namespace pfem
