#include "solve/AdaptiveStep.hpp"

#include <cstdio>

#include "core/InputError.hpp"

namespace pfem {

AdaptiveStep::AdaptiveStep(PfemStepSolver& solver, TimeStepControl& timeStep,
                           VolumeCorrection& volumeCorrection, Remesher& remesher,
                           const BodyForce& bodyForce)
    : solver_(solver),
      timeStep_(timeStep),
      volumeCorrection_(volumeCorrection),
      remesher_(remesher),
      bodyForce_(bodyForce) {
  // A record finer than minDeltaT could only be followed by steps the control refuses.
  if (const auto& ground = bodyForce.groundMotion();
      ground && timeStep.adjusts() && ground->shortestStep() < timeStep.minDeltaT()) {
    char text[160];
    std::snprintf(
        text, sizeof text,
        "the ground motion needs steps of %g s (%s), below minDeltaT %g of "
        "system/pfemSolution",
        ground->shortestStep(),
        ground->isTable() ? "its shortest interval between rows" : "a twentieth of its period",
        timeStep.minDeltaT());
    throw InputError(SourceLocation{ground->source(), 0, 0}, "", text);
  }
}

StepOutcome AdaptiveStep::solve(CaseState& state, std::vector<double>& volumes,
                                const WriteSchedule& writes, const std::string& remeshReason) {
  StepOutcome outcome;
  outcome.remeshReason = remeshReason;
  double dt = timeStep_.propose(state.nodes, state.time, writes, bodyForce_.maxStep(state.time));
  const double courantStep = timeStep_.unclipped();
  for (;;) {
    if (remesher_.meshCount() != solvedMesh_) connectivityChanged_ = true;
    solvedMesh_ = remesher_.meshCount();
    solver_.setDilationRates(volumeCorrection_.dilationRates(volumes, courantStep));
    // Backward Euler, with the body force's mean over the step (g itself without ground
    // motion): the ground's velocity change over the steps is the record's exactly.
    outcome.last =
        solver_.solve(state.nodes, state.triangles, dt,
                      bodyForce_.overStep(state.time, state.time + dt), connectivityChanged_);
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
