#pragma once
// Volume correction: each step asks the continuity equation of every material m for the
// uniform dilation that undoes its volume error over a relaxation time T,
//
//   div u = s_m,   s_m = (V0_m - V_m) / (V_m T),   T = relaxationSteps dt_Co,
//
// V_m the meshed area at the start of the step, V0_m that of the case's first time, and
// dt_Co the step the Courant limit proposes (not the step shortened to land on a write
// time or halved after a failure: a shorter step must not ask for a faster dilation, whose
// velocity would stay in the momentum and whose displacement could invert a sliver).
// Why: PFEM does not conserve volume by construction. The free-surface nodes carry p = 0
// instead of a continuity row, so the divergence of the elements along the surface is not
// constrained; and remeshing makes or drops elements where spray lands or leaves
// (doc/theory.md, "Volume audit and correction"). Both errors are small per step but add
// up over a run (the summary's "asked for" line says by how much). The correction is a feedback on
// the measured volume, like Baumgarte's constraint stabilization: it does not touch the momentum
// equation (a law whose viscosity depends on the state sees the strain rate less s_m, and
// s_m costs it no viscous stress: PfemStepSolver's materialStrainRate), and where the volume is
// right it is zero (water at rest, or a flow that keeps its
// volume). The velocity it adds is about |V0 - V|/V L / T, L the size of the body. It is reported:
// the run's summary gives the total volume it asked for, so the raw PFEM drift stays visible (and
// `active no` switches it off).
#include <vector>

#include "solve/PfemSolutionControls.hpp"

namespace pfem {

class VolumeCorrection {
 public:
  VolumeCorrection(const VolumeCorrectionControls& controls, std::vector<double> initialVolumes);

  // s_m for a step that starts with the volumes `current` (per material, in the order of
  // the initial volumes), with dt_Co = courantStep. All zero when inactive, and for a
  // material whose volume is 0 (nothing to dilate).
  const std::vector<double>& dilationRates(const std::vector<double>& current, double courantStep);

  // Call once the step with those rates succeeded: adds s_m V_m dt to the volume asked for.
  void stepAccepted(double dt);
  // The volumes to aim at from now on: V0 less what left the domain (VolumeAudit::reference),
  // so that water that left is not replaced (issue 12, row 14).
  void setReference(const std::vector<double>& reference);

  bool active() const { return controls_.active; }
  // Sum over the accepted steps of s_m V_m dt / V0_m: what the correction added (+) or
  // removed (-) as a fraction of V0_m.
  double requested(std::size_t material) const { return requested_[material]; }

 private:
  VolumeCorrectionControls controls_;
  std::vector<double> initial_, reference_, current_, rates_, requested_;
};

}  // namespace pfem
