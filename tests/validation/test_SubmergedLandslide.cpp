// The submergedLandslide tutorial: water and landslide particles triangulated together.
// atRest: a deposit under still water keeps the stratified hydrostatic state; sliding: a
// block slides down a bank into the reservoir and raises a wave, without a pressure spike
// where the two materials meet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {
constexpr double g = 9.81, rhoWater = 1000, rhoSlide = 2000;

void runCase(CaseRunner& c) {
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
}
}  // namespace

// h = 0.005 m, to t = 0.3 s. The bed carries rho_w g h_w + rho_s g h_s = 3924 N/m within 1%:
// the particles of the shared side of the two bodies belong to the deposit, which puts the
// interface of the mesh h/2 above that of the dictionary, +h/2 (rho_s - rho_w) g / p_bed =
// +0.62% here (+1.24% at h = 0.01). Nothing moves faster than 1e-3 m/s, a thousandth of
// sqrt(g h) for the 0.3 m column and a spacing in 5 s. (The force, not the pressure: the
// deposit creeps, and its pressure is some 5% above hydrostatic; see the tutorial's README.)
TEST(SubmergedLandslide, ADepositUnderStillWaterStaysAtRest) {
  CaseRunner c("submergedLandslide/atRest");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.005");
  c.setEntry("system/controlDict", "endTime", "0.3");
  runCase(c);
  const auto force = CaseRunner::table(c.dir() / "postProcessing/bedForce/0/force.dat");
  ASSERT_FALSE(force.empty());
  const double bed = -force.back()[2];
  const double expected = rhoWater * g * 0.2 + rhoSlide * g * 0.1;
  const CaseState state = readTimeFolder(listTimeFolders(c.dir()).back().path);
  double fastest = 0;
  for (std::size_t n = 0; n < state.nodes.size(); ++n)
    if (!state.nodes.isWall(n)) fastest = std::max(fastest, state.nodes.u[n].norm());
  std::printf("bed force %.6g N/m (expected %.6g, %+.2f%%), fastest particle %.3g m/s\n", bed,
              expected, 100 * (bed / expected - 1), fastest);
  EXPECT_NEAR(bed, expected, 0.01 * expected);
  EXPECT_LT(fastest, 1e-3);
}

// At h = 0.04 m (a quarter of the tutorial's resolution), to t = 1.2 s: the block enters
// the water (its front passes the waterline on the bank, x = 0.4 m), the wave reaches the
// gauge at x = 1 m (a crest of more than 1 cm), and no pressure anywhere exceeds what the
// physics can give: the deepest hydrostatic pressure, rho_s g times the bank's height 0.8 m,
// plus the stagnation pressure rho_s v^2 of a slide that fell that height freely,
// v^2 = 2 g 0.8 (47 kPa together). A spurious pressure where two densities meet would show
// as a spike above it.
TEST(SubmergedLandslide, ABlockSlidesIntoTheWaterAndRaisesAWave) {
  CaseRunner c("submergedLandslide/sliding");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.04");
  c.setEntry("system/controlDict", "endTime", "1.2");
  runCase(c);
  const auto front = CaseRunner::table(c.dir() / "postProcessing/slideFront/0/front.dat");
  const auto gauges = CaseRunner::table(c.dir() / "postProcessing/gauges/0/elevation.dat");
  ASSERT_FALSE(front.empty());
  ASSERT_FALSE(gauges.empty());
  double crest = -1;
  for (const auto& row : gauges) crest = std::max(crest, row[1] - 0.4);
  double highest = 0;
  bool finite = true;
  for (const auto& folder : listTimeFolders(c.dir())) {
    const CaseState state = readTimeFolder(folder.path);
    for (std::size_t n = 0; n < state.nodes.size(); ++n) {
      finite = finite && std::isfinite(state.nodes.p[n]) && state.nodes.u[n].allFinite();
      highest = std::max(highest, state.nodes.p[n]);
    }
  }
  std::printf("slide front %.3g m, crest at x = 1 m %.3g m, highest pressure %.4g Pa\n",
              front.back()[1], crest, highest);
  EXPECT_TRUE(finite);
  EXPECT_GT(front.back()[1], 0.4);
  EXPECT_GT(crest, 0.01);
  EXPECT_LT(highest, rhoSlide * g * 0.8 + rhoSlide * 2 * g * 0.8);
}
