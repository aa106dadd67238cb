#pragma once
// One time step as the time loop takes it: the step size from the Courant limit and the
// write times, the volume correction's dilation rates, the PFEM solve (PfemStepSolver);
// when the solve fails, dt is halved and the step tried again, and a step that did not
// start with a remesh remeshes once first (a sliver that inverts at any dt is cured by a
// new triangulation, not by a shorter step). It leaves the particles where they were: the
// caller moves them.
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "fem/BodyForce.hpp"
#include "mesh/Remesher.hpp"
#include "solve/PfemStepSolver.hpp"
#include "solve/TimeStepControl.hpp"
#include "solve/VolumeCorrection.hpp"

namespace pfem {

struct StepOutcome {
  bool converged = false;  // false: dt fell below minDeltaT (the state is as at the start)
  double dt = 0.0;         // the step taken
  double courant = 0.0;    // its Courant number, with the velocities it ended with
  StepReport last;         // the solve that succeeded (or the last one that failed)
  long iterations = 0;     // over all attempts, as are the counts and times below
  long factorizations = 0;
  long retries = 0;
  double assemblySeconds = 0.0, linearSolveSeconds = 0.0;
  std::string remeshReason;            // why the step remeshed ("" for not)
  std::vector<RemeshReport> remeshes;  // the remesh after a failure, if any
};

class AdaptiveStep {
 public:
  // All must outlive this object.
  AdaptiveStep(PfemStepSolver& solver, TimeStepControl& timeStep,
               VolumeCorrection& volumeCorrection, Remesher& remesher, const BodyForce& bodyForce);

  // Solves the step from state.time. `volumes`: each material's meshed area now (kept
  // current when it remeshes). remeshReason: why the caller remeshed before it ("" for
  // not): a step that remeshed already does not remesh after a failure.
  StepOutcome solve(CaseState& state, std::vector<double>& volumes, const WriteSchedule& writes,
                    const std::string& remeshReason);

 private:
  PfemStepSolver& solver_;
  TimeStepControl& timeStep_;
  VolumeCorrection& volumeCorrection_;
  Remesher& remesher_;
  const BodyForce& bodyForce_;
  long solvedMesh_ = -1;  // Remesher::meshCount() of the last solve
  bool connectivityChanged_ = true;
};

}  // namespace pfem
