// Dam break (tutorials/damBreak) against Martin & Moyce (1952): relative RMS error of the
// front Z over the measured points with T in [0.8, 3.3], after the best single delay
// dT in [0, 0.3], below 4%; maximum volume drift below 1%.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "support/CaseRunner.hpp"

using pfem::test::CaseRunner;

// The front is that of the main body (spray that lands ahead is left out, see
// post/FrontPosition.hpp) and the volume correction is on, as in the tutorial. Measured at
// a/16 (commit 0fbf96e): 2.20% after dT = 0.226, max drift 0.36%. The run is chaotic
// (spray, remeshing at the tip): small changes of the set-up give 0.7-3.2% and 0.3-0.6%
// (benchmarks/damBreak/scatter.sh), hence the tolerances rather than the
// measured values.
TEST(DamBreak, FrontFollowsMartinMoyceAndVolumeIsKept) {
  CaseRunner c("damBreak");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  const auto compare = c.run("compareFront", "-length 0.05715");
  ASSERT_EQ(compare.exitStatus, 0) << compare.output;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(compare.output, m, std::regex("after delay dT = ([0-9.]+): ([0-9.]+)%")))
      << compare.output;
  const double delay = std::stod(m[1]), error = std::stod(m[2]) / 100;
  RecordProperty("frontError", std::to_string(error));
  RecordProperty("delay", std::to_string(delay));
  EXPECT_LT(error, 0.04) << compare.output;
  EXPECT_GE(delay, 0.0);
  EXPECT_LE(delay, 0.3);

  const auto volume = CaseRunner::table(c.dir() / "postProcessing/volume/0/volume.dat");
  ASSERT_FALSE(volume.empty());
  double drift = 0;
  for (const auto& row : volume) drift = std::max(drift, std::abs(row[2]));
  EXPECT_LT(drift, 0.01);

  // The residual column at the back wall (the tutorial's `residual` gauge, h/2 from it):
  // 2a at the start, and only draining until t = 0.2 s (the surge reaches the far wall at
  // T = 3.3 and its reflection is not back by then): no sample above the one before by more
  // than h/4 (a remesh moves the top particle by a fraction of h), and lower at the end.
  const double a = 0.05715, h = a / 16;
  const auto residual = CaseRunner::table(c.dir() / "postProcessing/residual/0/elevation.dat");
  ASSERT_GT(residual.size(), 50u);
  EXPECT_NEAR(residual.front()[1], 2 * a, 0.25 * h);
  for (std::size_t k = 1; k < residual.size(); ++k)
    EXPECT_LE(residual[k][1], residual[k - 1][1] + 0.25 * h) << "t = " << residual[k][0];
  EXPECT_LT(residual.back()[1], 1.5 * a);
  EXPECT_GT(residual.back()[1], 0.0);
}
