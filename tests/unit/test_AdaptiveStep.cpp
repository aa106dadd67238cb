// One time step as the loop takes it: the proposed dt, the solve, and the halving after a
// failure; and the run statistics that count it.
#include <gtest/gtest.h>

#include <filesystem>

#include "mesh/MaterialAreas.hpp"
#include "post/RunStatistics.hpp"
#include "solve/AdaptiveStep.hpp"
#include "support/LatticeTank.hpp"

using namespace pfem;

namespace {
ControlDict fixedStep(double deltaT) {
  ControlDict control;
  control.endTime = 1.0;
  control.deltaT = deltaT;
  control.writeControl = WriteControl::timeStep;
  control.writeInterval = 10;
  return control;
}

CaseState waterAtRest() {
  CaseState state = makeLatticeTank(LatticeTankOptions{});
  state.nodes.materialNames = {"water"};
  return state;
}
}  // namespace

TEST(BodyForce, IsGravityAtAllTimes) {
  const BodyForce b(Vector(0, -9.81));
  EXPECT_EQ(b.at(0.0), Vector(0, -9.81));
  EXPECT_EQ(b.at(12.5), b.gravity());
}

TEST(AdaptiveStep, WaterAtRestTakesTheStepItWasGivenInOneAttempt) {
  const ControlDict control = fixedStep(1e-3);
  CaseState state = waterAtRest();
  std::vector<double> volumes = materialAreas(state.nodes, state.triangles);
  PfemStepSolver solver(StepSettings{}, TransportProperties::newtonian("water", 1000, 1e-3));
  TimeStepControl timeStep(control, TimeStepControls{});
  VolumeCorrection correction(VolumeCorrectionControls{}, volumes);
  Remesher remesher{RemeshingControls{}};
  const BodyForce gravity(Vector(0, -9.81));
  AdaptiveStep step(solver, timeStep, correction, remesher, gravity);
  WriteSchedule writes(control, 0.0, 0);

  const StepOutcome outcome = step.solve(state, volumes, writes, "");
  ASSERT_TRUE(outcome.converged) << outcome.last.failure;
  EXPECT_EQ(outcome.dt, 1e-3);
  EXPECT_EQ(outcome.retries, 0);
  EXPECT_TRUE(outcome.remeshes.empty());
  EXPECT_EQ(outcome.remeshReason, "");
  EXPECT_EQ(outcome.iterations, outcome.last.iterations);
  // Hydrostatic: the particles stay at rest to round-off (P1 holds the linear pressure;
  // test_PatchTests bounds the speeds by 1e-12 m/s, here |u| dt / h with dt / h = 1e-2).
  EXPECT_LT(outcome.courant, 1e-12);

  // The run statistics count the step and its attempts.
  RunStatistics statistics(1, 0.0, Stopwatch{});
  statistics.stepTaken(outcome, MotionReport{});
  EXPECT_EQ(statistics.steps(), 1);
  EXPECT_EQ(statistics.iterations(), outcome.iterations);
}

TEST(RunStatistics, CountsTheVolumeRemeshingChangesAfterTheFirstStepOnly) {
  RunStatistics statistics(2, 0.0, Stopwatch{});
  RemeshReport remesh;
  remesh.volumeChange = {0.5, -0.25};
  statistics.remeshed(remesh);  // before the first step: it makes the mesh V0 is taken on
  EXPECT_EQ(statistics.remeshVolumeChange(), (std::vector<double>{0, 0}));
  statistics.stepTaken(StepOutcome{}, MotionReport{});
  statistics.remeshed(remesh);
  StepOutcome failedOnce;
  failedOnce.remeshes.push_back(remesh);  // the remesh after a failure counts too
  statistics.stepTaken(failedOnce, MotionReport{});
  EXPECT_EQ(statistics.remeshVolumeChange(), (std::vector<double>{1.0, -0.5}));
  EXPECT_EQ(statistics.remeshes(), 3);
  EXPECT_EQ(statistics.steps(), 2);
}
