#include "solve/AdaptiveStep.hpp"

#include <cstdio>

namespace pfem {

AdaptiveStep::AdaptiveStep(PfemStepSolver& solver, TimeStepControl& timeStep,
                           VolumeCorrection& volumeCorrection, Remesher& remesher,
                           const BodyForce& bodyForce)
    : solver_(solver),
      timeStep_(timeStep),
      volumeCorrection_(volumeCorrection),
      remesher_(remesher),
      bodyForce_(bodyForce) {}

StepOutcome AdaptiveStep::solve(CaseState& state, std::vector<double>& volumes,
                                const WriteSchedule& writes, const std::string& remeshReason) {
  StepOutcome outcome;
  outcome.remeshReason = remeshReason;
  double dt = timeStep_.propose(state.nodes, state.time, writes);
  const double courantStep = timeStep_.unclipped();
  for (;;) {
    if (remesher_.meshCount() != solvedMesh_) connectivityChanged_ = true;
    solvedMesh_ = remesher_.meshCount();
    solver_.setDilationRates(volumeCorrection_.dilationRates(volumes, courantStep));
    // Backward Euler: the body force at the end of the step.
    outcome.last = solver_.solve(state.nodes, state.triangles, dt, bodyForce_.at(state.time + dt),
                                 connectivityChanged_);
    outcome.assemblySeconds += outcome.last.assemblySeconds;
    outcome.linearSolveSeconds += outcome.last.linearSolveSeconds;
    outcome.iterations += outcome.last.iterations;
    outcome.factorizations += outcome.last.factorizations;
    if (outcome.last.converged) break;
    ++outcome.retries;
    std::printf("  step at t = %.6g with dt = %.3g failed (%s): retrying with dt/2\n", state.time,
                dt, outcome.last.failure.c_str());
    if (!timeStep_.halve()) return outcome;
    dt = timeStep_.current();
    connectivityChanged_ = true;  // the failed attempt may have left a partial factorization
    if (outcome.remeshReason.empty()) {
      outcome.remeshReason = "failure";
      outcome.remeshes.push_back(remesher_.remesh(state, volumes));
    }
  }
  connectivityChanged_ = false;
  volumeCorrection_.stepAccepted(dt);
  outcome.converged = true;
  outcome.dt = dt;
  outcome.courant = courantNumber(state.nodes, dt);
  return outcome;
}

}  // namespace pfem
