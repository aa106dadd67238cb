// Time step control and write times: Courant limit, growth limit, landing exactly on write
// and end times, halving.
#include <gtest/gtest.h>

#include "core/InputError.hpp"
#include "solve/TimeStepControl.hpp"

using namespace pfem;

namespace {
Nodes oneParticle(double speed, double h) {
  Nodes n;
  n.add(Vector(0, 0), Vector(speed, 0), h, 0, 0, -1, 0);
  n.add(Vector(1, 0), Vector(0, 0), h, 1, -1, 0, NodeFlag::wall);
  return n;
}

ControlDict adjustable() {
  ControlDict c;
  c.startTime = 0;
  c.endTime = 1.0;
  c.deltaT = 1e-3;
  c.adjustTimeStep = true;
  c.maxCo = 0.5;
  c.maxDeltaT = 0.05;
  c.writeControl = WriteControl::adjustableRunTime;
  c.writeInterval = 0.1;
  return c;
}
}  // namespace

TEST(TimeStepControl, CourantNumberIgnoresWallNodes) {
  Nodes n = oneParticle(2.0, 0.01);
  n.u[1] = Vector(100, 0);  // a wall node never moves; its value must not count
  EXPECT_DOUBLE_EQ(courantNumber(n, 1e-3), 2.0 * 1e-3 / 0.01);
}

TEST(TimeStepControl, FreshStartBeginsWithDeltaTThenGrowsByAtMostMaxIncrease) {
  const ControlDict c = adjustable();
  TimeStepControl control(c, TimeStepControls{1e-9, 1.2}, 0.0);
  WriteSchedule writes(c, 0.0, 0);
  const Nodes n = oneParticle(0.0, 0.01);
  EXPECT_DOUBLE_EQ(control.propose(n, 0.0, writes), 1e-3);
  EXPECT_DOUBLE_EQ(control.propose(n, 1e-3, writes), 1.2e-3);
}

TEST(TimeStepControl, CourantLimitHolds) {
  const ControlDict c = adjustable();
  TimeStepControl control(c, TimeStepControls{1e-9, 1e9}, 1.0);
  WriteSchedule writes(c, 0.0, 0);
  const Nodes n = oneParticle(10.0, 0.01);  // maxCo h / |u| = 0.5 * 0.01 / 10 = 5e-4
  const double dt = control.propose(n, 0.0, writes);
  EXPECT_NEAR(dt, 5e-4, 1e-15);
  EXPECT_NEAR(courantNumber(n, dt), 0.5, 1e-12);
}

TEST(TimeStepControl, LandsExactlyOnWriteTimes) {
  const ControlDict c = adjustable();
  TimeStepControl control(c, TimeStepControls{1e-9, 1e9}, 1.0);
  WriteSchedule writes(c, 0.0, 0);
  const Nodes n = oneParticle(0.0, 0.01);
  double t = 0;
  int writesSeen = 0;
  std::int64_t index = 0;
  while (t < c.endTime) {
    const double dt = control.propose(n, t, writes);
    ASSERT_GT(dt, 0);
    t = control.landingTime() >= 0 ? control.landingTime() : t + dt;
    if (writes.stepEnded(t, ++index)) {
      ++writesSeen;
      // Write times are exact multiples of the interval, not sums of steps.
      EXPECT_DOUBLE_EQ(t, writesSeen * 0.1);
    }
    ASSERT_LT(index, 1000);
  }
  EXPECT_EQ(t, 1.0);
  EXPECT_EQ(writesSeen, 10);
}

TEST(TimeStepControl, TimeStepWriteControlCountsSteps) {
  ControlDict c = adjustable();
  c.writeControl = WriteControl::timeStep;
  c.writeInterval = 3;
  WriteSchedule writes(c, 0.0, 0);
  int written = 0;
  for (std::int64_t i = 1; i <= 9; ++i) written += writes.stepEnded(0.01 * i, i);
  EXPECT_EQ(written, 3);
}

TEST(TimeStepControl, HalvingStopsBelowMinDeltaT) {
  const ControlDict c = adjustable();
  TimeStepControl control(c, TimeStepControls{1e-4, 1.2}, 0.0);
  WriteSchedule writes(c, 0.0, 0);
  control.propose(oneParticle(0, 0.01), 0.0, writes);  // 1e-3
  EXPECT_TRUE(control.halve());                        // 5e-4
  EXPECT_TRUE(control.halve());                        // 2.5e-4
  EXPECT_TRUE(control.halve());                        // 1.25e-4
  EXPECT_FALSE(control.halve());                       // 6.25e-5 < 1e-4
}

// A run that stops at minDeltaT writes its last good state; that folder must carry the
// step the state came with, not the halved one below minDeltaT (a restart from it, after
// lowering maxCo say, failed at once: it began at 9e-8 s with minDeltaT 1e-7).
TEST(TimeStepControl, AnAbandonedStepSavesTheStepTheStateCameWith) {
  const ControlDict c = adjustable();
  const Nodes n = oneParticle(0.1, 0.01);
  WriteSchedule writes(c, 0.0, 0);
  TimeStepControl control(c, TimeStepControls{1e-4, 1.2});
  const double first = control.propose(n, 0.0, writes);  // deltaT, 1e-3: accepted
  const double second = control.propose(n, first, writes);
  EXPECT_DOUBLE_EQ(second, 1.2 * first);
  while (control.halve()) {
  }
  control.abandonStep();
  CaseState saved;
  control.save(saved);
  EXPECT_EQ(saved.solverState.at("deltaT"), first);
  // Restarted from it, the run proposes the step that failed, as the straight run did.
  TimeStepControl restarted(c, TimeStepControls{1e-4, 1.2});
  restarted.restore(saved);
  EXPECT_EQ(restarted.propose(n, first, writes), second);
}

TEST(TimeStepControl, RestartContinuesTheSameSequence) {
  // A run continued from a write time with the saved unclipped step proposes the same
  // steps as the straight run: the basis of an exact restart.
  const ControlDict c = adjustable();
  const Nodes n = oneParticle(0.3, 0.01);
  TimeStepControl straight(c, TimeStepControls{1e-9, 1.2}, 0.0);
  WriteSchedule writesStraight(c, 0.0, 0);
  double t = 0;
  std::int64_t i = 0;
  double savedStep = 0, savedTime = 0;
  std::vector<double> after;
  while (t < 0.5) {
    const double dt = straight.propose(n, t, writesStraight);
    t = straight.landingTime() >= 0 ? straight.landingTime() : t + dt;
    const bool write = writesStraight.stepEnded(t, ++i);
    if (savedTime > 0) after.push_back(dt);
    if (write && savedTime == 0 && t > 0.15) savedTime = t, savedStep = straight.unclipped();
  }
  TimeStepControl restarted(c, TimeStepControls{1e-9, 1.2}, savedStep);
  WriteSchedule writesRestarted(c, savedTime, 0);
  t = savedTime;
  for (double expected : after) {
    const double dt = restarted.propose(n, t, writesRestarted);
    EXPECT_EQ(dt, expected);
    t = restarted.landingTime() >= 0 ? restarted.landingTime() : t + dt;
    writesRestarted.stepEnded(t, ++i);
  }
}

TEST(TimeStepControl, RestartStateContinuesTheGrowthOfTheStep) {
  const ControlDict c = adjustable();
  const Nodes n = oneParticle(0.1, 0.01);  // Courant limit 0.05 s: maxDeltaT
  WriteSchedule writes(c, 0.0, 0);
  TimeStepControl straight(c, TimeStepControls{1e-9, 1.2});
  straight.propose(n, 0.0, writes);
  CaseState saved;
  straight.save(saved);
  EXPECT_EQ(saved.solverState.at("deltaT"), straight.unclipped());

  TimeStepControl restarted(c, TimeStepControls{1e-9, 1.2});
  restarted.restore(saved);
  EXPECT_EQ(restarted.propose(n, 0.0, writes), straight.propose(n, 0.0, writes));
  // A folder without the key is a fresh start: deltaT first.
  TimeStepControl fresh(c, TimeStepControls{1e-9, 1.2});
  fresh.restore(CaseState{});
  EXPECT_EQ(fresh.propose(n, 0.0, writes), c.deltaT);
}

TEST(TimeStepControl, StepEndIsTheLandingTimeOrTimePlusTheStep) {
  const ControlDict c = adjustable();
  const Nodes n = oneParticle(0.1, 0.01);
  WriteSchedule writes(c, 0.0, 0);
  TimeStepControl control(c, TimeStepControls{1e-9, 1.2});
  const double dt = control.propose(n, 0.0, writes);
  EXPECT_EQ(control.stepEnd(0.0), 0.0 + dt);
  // From just before a write time the step lands on it exactly.
  control.propose(n, 0.1 - 1e-4, writes);
  EXPECT_EQ(control.stepEnd(0.1 - 1e-4), writes.nextWriteTime());
}

// Issue 12, row 6: limits that leave no step to take are refused when the control is made
// (before the first step), at the controlDict key when it was read from one.
TEST(TimeStepControl, RefusesLimitsBelowMinDeltaT) {
  auto message = [](const ControlDict& c, double minDeltaT) -> std::string {
    try {
      TimeStepControl control(c, TimeStepControls{minDeltaT, 1.2});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  ControlDict c = adjustable();
  EXPECT_EQ(message(c, 1e-7), "");
  EXPECT_NE(message(c, 2e-3).find("deltaT 0.001 is below minDeltaT 0.002"), std::string::npos);
  c.deltaT = 0.1;
  EXPECT_NE(message(c, 0.06).find("maxDeltaT 0.05 is below minDeltaT 0.06"), std::string::npos);
  c.maxDeltaT = 1;
  c.deltaT = 0.5;
  EXPECT_NE(message(c, 0.2).find("writeInterval 0.1 is below minDeltaT 0.2"), std::string::npos);
  c.writeControl = WriteControl::runTime;  // writes do not shorten the steps
  EXPECT_EQ(message(c, 0.2), "");
  // Read from a controlDict: the error is at the key.
  const Dictionary dict = Dictionary::fromString(
      "startTime 0;\nendTime 1;\ndeltaT 1e-9;\nwriteInterval 10;\n", "controlDict");
  const std::string at = message(ControlDict::read(dict), 1e-7);
  EXPECT_NE(at.find("controlDict:3:"), std::string::npos) << at;
  EXPECT_NE(at.find("in 'deltaT'"), std::string::npos) << at;
  EXPECT_NE(at.find("system/pfemSolution"), std::string::npos) << at;
}
