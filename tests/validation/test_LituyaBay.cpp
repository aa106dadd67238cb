// The lituyaBay tutorial (issue 11): a slide launched at 110 m/s down a 45 degree ramp into a
// reservoir 122 m deep, at 32 m (half the tutorial's resolution, a quarter of its particles)
// to t = 40 s: the impact, the cavity, the wave's crossing to the gauges and its run-up on
// the headland, in about 10 s of wall time. What must hold at any resolution: the slide
// enters at the imposed speed, the wave reaches the gauges and the headland, no particle
// ends up behind a wall, one that leaves the domain box is removed and counted, no value is
// NaN, and no material loses or gains a large part of its volume (see the bounds below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {
// How far a particle is inside the basin: its height normal to the wall below it, the
// ramp (y = -x) up to x = 122, the bed (y = -122) to 1220, the headland (y = x - 1342) to
// its crest at 600 m and the crest (y = 600) to its end at x = 2042; water that overtops
// and falls off the crest's end has no wall below it (it leaves the domain at x = 2100).
double insideBasin(const Vector& x) {
  const double sqrt2 = std::sqrt(2.0);
  if (x.x() <= 122) return (x.x() + x.y()) / sqrt2;
  if (x.x() <= 1220) return x.y() + 122;
  if (x.y() <= 600 && x.x() <= 1942) return (x.y() - x.x() + 1342) / sqrt2;
  if (x.x() <= 2042) return x.y() - 600;
  return std::numeric_limits<double>::infinity();
}
}  // namespace

TEST(LituyaBay, TheSlideEntersAtItsSpeedAndItsWaveCrossesTheBay) {
  CaseRunner c("lituyaBay", "-coarse");
  c.setEntry("system/blockPfemMeshDict", "spacing", "32");
  c.setEntry("system/controlDict", "endTime", "40");
  c.setEntry("system/controlDict", "writeInterval", "1");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  // The slide's centre of mass over its first 0.5 s: 110 m/s imposed along the ramp, plus
  // g sin(45) t = 3.5 m/s at most from gravity, less the water's drag once it enters.
  const auto centre = CaseRunner::table(c.dir() / "postProcessing/slideCentre/0/centreOfMass.dat");
  ASSERT_GT(centre.size(), 2u);
  std::size_t k = 0;
  while (k + 1 < centre.size() && centre[k + 1][0] <= 0.5) ++k;
  const double speed = std::hypot(centre[k][1] - centre[0][1], centre[k][2] - centre[0][2]) /
                       (centre[k][0] - centre[0][0]);

  // The wave: the water column's top at the gauges (y = 0 is the still water level).
  const auto gauges = CaseRunner::table(c.dir() / "postProcessing/gauges/0/elevation.dat");
  ASSERT_FALSE(gauges.empty());
  const auto runup = CaseRunner::table(c.dir() / "postProcessing/runup/0/runup.dat");
  ASSERT_FALSE(runup.empty());
  const double highestRunup = runup.back()[2];
  double at600 = -1e9, at885 = -1e9;
  for (const auto& row : gauges) {
    if (std::isfinite(row[1])) at600 = std::max(at600, row[1]);
    if (std::isfinite(row[2])) at885 = std::max(at885, row[2]);
  }

  // Every particle of every written folder inside the basin (a clearance of a tenth of a
  // spacing is allowed: the wall guard keeps them 0.15 h off), and every value finite.
  double deepest = 1e9;
  bool finite = true;
  for (const auto& folder : listTimeFolders(c.dir())) {
    const CaseState state = readTimeFolder(folder.path);
    for (std::size_t n = 0; n < state.nodes.size(); ++n) {
      if (state.nodes.isWall(n)) continue;
      finite = finite && std::isfinite(state.nodes.p[n]) && state.nodes.u[n].allFinite() &&
               state.nodes.x[n].allFinite();
      deepest = std::min(deepest, insideBasin(state.nodes.x[n]));
    }
  }

  // The volume of each material (volume.dat: time, V_water, V_landslide, drift_water,
  // drift_landslide, ...).
  const auto volume = CaseRunner::table(c.dir() / "postProcessing/volume/0/volume.dat");
  ASSERT_FALSE(volume.empty());
  // The drift the mesh makes, with what left the domain (removed, counted) added back: the
  // correction aims at V0 less what left, so that is what it answers for.
  const auto initial = [&](int v, int drift) {
    return volume.front()[v] / (1 + volume.front()[drift]);
  };
  const auto meshDrift = [&](int v, int drift, int removed) {
    const double V0 = initial(v, drift);
    double largest = 0;
    for (const auto& row : volume)
      largest = std::max(largest, std::abs((row[v] + row[removed]) / V0 - 1));
    return largest;
  };
  const double waterDrift = meshDrift(1, 3, 5), slideDrift = meshDrift(2, 4, 6);
  const double waterLeft = volume.back()[5] / initial(1, 3);

  // Particles that leave the domain box (spray, water off the crest's end) are removed and
  // counted: the summary's count, and h^2 each in volume.dat's removed columns.
  const std::string key = "left the domain, ";
  const std::size_t at = solver.output.find(key);
  ASSERT_NE(at, std::string::npos) << solver.output;
  const std::size_t open = solver.output.rfind('(', at);
  const long left = std::strtol(solver.output.c_str() + open + 1, nullptr, 10);
  const double removedVolume = volume.back()[5] + volume.back()[6];
  EXPECT_DOUBLE_EQ(removedVolume, left * 32.0 * 32.0);

  std::printf("particles left the domain %ld (%.0f m2 removed)\n", left, removedVolume);
  std::printf(
      "slide speed over 0.5 s %.1f m/s; wave at 600 m %.0f m, at 885 m %.0f m; run-up %.0f m; "
      "deepest particle %.2f m inside the walls; largest volume drift (what left added back) "
      "water %.2f%%, landslide %.2f%%\n",
      speed, at600, at885, highestRunup, deepest, 100 * waterDrift, 100 * slideDrift);
  std::printf("water that left the domain %.2f%% of V0\n", 100 * waterLeft);
  EXPECT_NEAR(speed, 110, 8);
  // Fritz: more than 200 m at 600 m, 152 m at 885 m. At 32 m (four particles in the depth)
  // only the crossing is asked for: a wave many times the still water's depth at both.
  EXPECT_GT(at600, 50);
  EXPECT_GT(at885, 50);
  EXPECT_GT(highestRunup, 100);
  // The wall guard keeps particles 0.15 h = 4.8 m off the walls: none may be behind one.
  EXPECT_GT(deepest, 0);
  EXPECT_TRUE(finite);
  // The case runs with the volume correction, so these are what it leaves: what the alpha
  // shape's bridging of the cavity adds or takes faster than the correction's relaxation;
  // the slide keeps its volume (without the correction +15% here and +16% at 16 m, from the
  // particles inserted along its interface). The water that overtops the crest and falls
  // off its end, and spray, leave the domain (counted above; the correction does not
  // replace them): 0.7% of the water here; not more than a quarter. The bounds catch a
  // correction that does not act, a body that loses its particles or a mesh that swallows
  // the bay, not percents.
  EXPECT_LT(waterDrift, 0.06);
  EXPECT_LT(slideDrift, 0.06);
  EXPECT_LT(waterLeft, 0.25);
}

// The slide at 11.3 m through the ramp-bed corner, where its fast bottom row runs from the
// freeSlip ramp into the noSlip bed (t = 2-2.5 s). With the laws taking the iterate's
// pressure (`nonlinear { lawPressure iterate; }`) this run stopped at t = 2.226 s: the
// plug's viscosity n p tan(phi) and the pressure its stress needs fed each other within the
// step, the corner reached 6e10 Pa and every step down to minDeltaT failed. With the start
// of the step's (the default) it passes. The slide's pressure is then bounded by what the
// flow makes, not by that loop: at the written times up to 2.5 s at most 8.6e7 Pa (at the
// impact, rho v^2 of the slide at 110 m/s is 2e7 Pa, an incompressible impact's transient
// several times that; near the pinned corner a few 1e7); 2e8 Pa catches the runaway.
TEST(LituyaBay, TheSlidePassesTheRampBedCornerAt11m) {
  CaseRunner c("lituyaBay", "-corner");
  c.setEntry("system/blockPfemMeshDict", "spacing", "11.3");
  c.setEntry("system/controlDict", "endTime", "2.6");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  double highest = 0;
  for (const auto& folder : listTimeFolders(c.dir())) {
    const CaseState state = readTimeFolder(folder.path);
    for (std::size_t n = 0; n < state.nodes.size(); ++n)
      if (state.nodes.material[n] == 1) highest = std::max(highest, std::abs(state.nodes.p[n]));
  }
  std::printf("largest |p| in the slide at the written times up to 2.6 s: %.3g Pa\n", highest);
  EXPECT_LT(highest, 2e8);
}
