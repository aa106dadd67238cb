// The force of water at rest on its walls (src/post/ImpactForce.hpp), from the solver's own
// time folders: on a vertical side 1/2 rho g H^2, on the bed rho g H L, on a 45 degree bank
// 1/2 rho g H^2 / sin 45 normal to it, each within 1%. The stress of the discrete solution is
// exact for water at rest (p linear, tau = 0), so the 1% is the margin for the waterline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "post/ImpactForce.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {

constexpr double rho = 1000, g = 9.81, H = 0.1, mu = 1e-3;

CaseState lastState(const CaseRunner& c) {
  EXPECT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  EXPECT_EQ(solver.exitStatus, 0) << solver.output;
  return readTimeFolder(listTimeFolders(c.dir()).back().path);
}

// The segments whose two nodes satisfy `where`.
WallForce forceWhere(const CaseState& state, const std::function<bool(const Vector&)>& where) {
  return forceOnWall(
      state, [](std::size_t) { return mu; },
      [&](std::size_t s) {
        return where(state.nodes.x[state.wallSegments[s][0]]) &&
               where(state.nodes.x[state.wallSegments[s][1]]);
      });
}

}  // namespace

TEST(ImpactForce, HydrostaticForcesOnTheSidesAndTheBedOfATank) {
  CaseRunner c("hydrostaticTank");
  const CaseState state = lastState(c);
  const double L = 0.1, tolerance = 1e-9;
  const WallForce left = forceWhere(state, [&](const Vector& x) { return x.x() < tolerance; });
  const WallForce right = forceWhere(state, [&](const Vector& x) { return x.x() > L - tolerance; });
  const WallForce bed = forceWhere(state, [&](const Vector& x) { return x.y() < tolerance; });
  const double side = 0.5 * rho * g * H * H;  // 49.05 N/m
  std::printf("left %.6g right %.6g (1/2 rho g H^2 %.6g), bed %.6g (rho g H L %.6g) N/m\n",
              left.total.x(), right.total.x(), side, bed.total.y(), rho * g * H * L);
  EXPECT_NEAR(left.total.x(), -side, 0.01 * side);
  EXPECT_NEAR(right.total.x(), side, 0.01 * side);
  EXPECT_NEAR(left.total.y(), 0.0, 0.01 * side);
  EXPECT_NEAR(bed.total.y(), -rho * g * H * L, 0.01 * rho * g * H * L);
  EXPECT_NEAR(bed.total.x(), 0.0, 0.01 * side);
  // The wetted part of a side is its height under water.
  EXPECT_NEAR(left.wettedLength, H, 1e-9);
  EXPECT_NEAR(left.normal.x(), -1.0, 1e-12);
}

TEST(ImpactForce, HydrostaticForceOnA45DegreeBank) {
  CaseRunner c("slopingTank");
  const CaseState state = lastState(c);
  // The bank runs from (0.1 0) at 45 degrees: its points have y = x - 0.1.
  const WallForce bank = forceWhere(state, [](const Vector& x) {
    return std::abs(x.y() - (x.x() - 0.1)) < 1e-9 && x.x() > 0.1 - 1e-9;
  });
  const double normal = 0.5 * rho * g * H * H / std::sin(M_PI / 4);  // 69.4 N/m
  std::printf("bank normal %.6g (1/2 rho g H^2 / sin 45 %.6g) N/m\n", bank.total.dot(bank.normal),
              normal);
  EXPECT_NEAR(bank.total.dot(bank.normal), normal, 0.01 * normal);
  const Vector tangent(bank.normal.y(), -bank.normal.x());
  EXPECT_NEAR(bank.total.dot(tangent), 0.0, 0.01 * normal);
  EXPECT_NEAR(bank.normal.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(bank.normal.y(), -std::sqrt(0.5), 1e-12);
}

// The same force from the two front ends, on the same time folders: the solver's function
// (slopingTank's bankForce) at every step, and computeImpactForce -patch on the written
// folders; and its errors.
TEST(ImpactForce, FunctionObjectAndUtilityGiveTheHydrostaticForce) {
  CaseRunner c("slopingTank", "utility");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  ASSERT_EQ(c.run("pfemFoamLikeSolver").exitStatus, 0);
  const double normal = 0.5 * rho * g * H * H / std::sin(M_PI / 4);
  const auto steps = CaseRunner::table(c.dir() / "postProcessing/bankForce/0/force.dat");
  ASSERT_GT(steps.size(), 50u);
  for (const auto& row : steps) {  // time Fx Fy Fn Ft
    EXPECT_NEAR(row[3], normal, 0.01 * normal) << "t = " << row[0];
    EXPECT_NEAR(row[4], 0.0, 0.01 * normal) << "t = " << row[0];
  }
  const auto utility = c.run("computeImpactForce", "-patch slope -patch bed");
  ASSERT_EQ(utility.exitStatus, 0) << utility.output;
  EXPECT_NE(utility.output.find("impactForce_slope: largest |F| 69.3"), std::string::npos)
      << utility.output;
  const auto folders = CaseRunner::table(c.dir() / "postProcessing/impactForce_slope/0/force.dat");
  ASSERT_EQ(folders.size(), 11u);  // 0, 0.1, ..., 1
  for (const auto& row : folders) {
    if (row[0] == 0) continue;  // 0/ holds no pressure yet
    // At a written time the solver's row for that time holds the same numbers.
    const auto same = std::find_if(steps.begin(), steps.end(),
                                   [&](const auto& s) { return std::abs(s[0] - row[0]) < 1e-9; });
    ASSERT_NE(same, steps.end()) << row[0];
    for (int k = 1; k < 5; ++k) EXPECT_NEAR(row[k], (*same)[k], 1e-9 * normal) << row[0];
  }
  const auto bed = CaseRunner::table(c.dir() / "postProcessing/impactForce_bed/0/force.dat");
  EXPECT_NEAR(bed.back()[2], -rho * g * H * 0.1, 1e-9 * rho * g * H);  // the bed is 0.1 m

  // A patch that is not there: the case's patches named, nothing written.
  const auto wrong = c.run("computeImpactForce", "-patch slop -overwrite");
  EXPECT_EQ(wrong.exitStatus, 1);
  EXPECT_NE(wrong.output.find("no patch 'slop' (did you mean 'slope'?)"), std::string::npos)
      << wrong.output;
  EXPECT_FALSE(std::filesystem::exists(c.dir() / "postProcessing/impactForce_slop"));
  // Without -patch, the controlDict's impactForce functions: bankForce, whose solver results
  // at 0/ are there already.
  const auto again = c.run("computeImpactForce");
  EXPECT_EQ(again.exitStatus, 1);
  EXPECT_NE(again.output.find("postProcessing/bankForce/0 exists"), std::string::npos)
      << again.output;
  EXPECT_EQ(c.run("computeImpactForce", "-overwrite -latestTime").exitStatus, 0);
  EXPECT_TRUE(std::filesystem::exists(c.dir() / "postProcessing/bankForce/1/force.dat"));
}

// Parts of one patch: hydrostaticTank's single wall `tank` runs up the left side (30
// segments of h = 0.005 m), along the bed (20) and up the right side (30). Its first 30
// segments carry the left side's 1/2 rho g H^2, a box around the bed the bed's rho g H L.
TEST(ImpactForce, SegmentRangeAndBoxSelectPartsOfAPatch) {
  CaseRunner c("hydrostaticTank", "-parts");
  c.setEntry("system/controlDict", "endTime", "0.1");
  std::string control = CaseRunner::read(c.dir() / "system/controlDict");
  control.insert(control.find('{', control.find("functions")) + 1,
                 "\n    leftSide { type impactForce; patches (tank); segments (0 29); }"
                 "\n    bed { type impactForce; patches (tank); box { min (-0.01 -0.01); "
                 "max (0.11 0.001); } width 2; }\n");
  CaseRunner::write(c.dir() / "system/controlDict", control);
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  const auto left = CaseRunner::table(c.dir() / "postProcessing/leftSide/0/force.dat");
  const auto bed = CaseRunner::table(c.dir() / "postProcessing/bed/0/force.dat");
  ASSERT_FALSE(left.empty());
  ASSERT_FALSE(bed.empty());
  const double side = 0.5 * rho * g * H * H, weight = rho * g * H * 0.1;
  EXPECT_NEAR(left.back()[1], -side, 1e-9 * side);  // time Fx Fy Fn Ft
  EXPECT_NEAR(left.back()[2], 0.0, 1e-9 * side);
  EXPECT_NEAR(bed.back()[2], -weight, 1e-9 * weight);
  EXPECT_NEAR(bed.back()[1], 0.0, 1e-9 * weight);
  EXPECT_NEAR(bed.back()[6], -2 * weight, 1e-9 * weight);  // FyWidth over 2 m [N]
}
