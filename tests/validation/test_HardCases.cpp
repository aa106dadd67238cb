// Hard cases (issue 12, requirement 7): each completes without NaN, with its volume drift and
// the volume that left the domain reported, and bounded. Coarse lattices keep each run to a
// fraction of a second.
//
// The bounds. With the volume correction on (the default), the meshed volume is pulled
// back to its reference, V0 less the volume that left the domain (h^2 per particle), within
// relaxationSteps steps; what it cannot undo at once is what one remesh changes: the
// triangles along the free surface that the alpha shape keeps or drops, at most a layer of
// half elements, (free-surface length x h / 2). Doubled for a surface that folds and
// splashes, the drift bound of a case is
//   B = (free-surface length at the start) x h / V0,
// and the accounting residual |V_end + V_removed - V0| / V0 may exceed it by the mismatch
// between h^2 and the area a removed particle had in the mesh (one on the free surface
// stands for about h^2 / 2): B + V_removed / 2. The largest drift, which includes what
// left, stays below B + V_removed.
// Each test prints its numbers and records them (RecordProperty).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {

struct HardRun {
  double maxDrift = 0, finalDrift = 0, removed = 0;  // fractions of V0
  std::size_t particlesRemoved = 0;
  int retries = 0;
};

double summaryNumber(const std::string& output, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(pattern))) return NAN;
  return std::stod(m[1].str());
}

// Runs blockPfemMesh and the solver, checks that the run ended at endTime with every value
// of every written folder finite, and reads the summary.
HardRun run(CaseRunner& c, double endTime, const std::string& name) {
  HardRun r;
  const auto mesh = c.run("blockPfemMesh");
  EXPECT_EQ(mesh.exitStatus, 0) << mesh.output;
  const auto solver = c.run("pfemFoamLikeSolver");
  EXPECT_EQ(solver.exitStatus, 0) << solver.output;
  const auto folders = listTimeFolders(c.dir());
  EXPECT_GE(folders.size(), 2u);
  if (folders.empty()) return r;
  EXPECT_NEAR(folders.back().value, endTime, 1e-12);
  for (const auto& folder : folders) {
    const CaseState s = readTimeFolder(folder.path);
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
      if (!(s.nodes.x[i].allFinite() && s.nodes.u[i].allFinite() && std::isfinite(s.nodes.p[i]))) {
        ADD_FAILURE() << "not finite: node " << i << " at t = " << folder.name;
        return r;
      }
  }
  const std::string& out = solver.output;
  r.maxDrift = summaryNumber(out, "volume drift water +max ([-+0-9.e]+)");
  r.finalDrift = summaryNumber(out, "volume drift water +max [-+0-9.e]+ +final ([-+0-9.e]+)");
  const double removed = summaryNumber(out, "volume removed water +([-+0-9.e]+)");
  r.removed = std::isnan(removed) ? 0.0 : removed;
  r.particlesRemoved = std::size_t(summaryNumber(out, "particles removed +([0-9]+)"));
  r.retries = int(summaryNumber(out, "\\(([0-9]+) step retries\\)"));
  EXPECT_FALSE(std::isnan(r.maxDrift)) << out;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
  std::printf(
      "%s: max drift %.4f, final drift %+.4f, removed %.4f of V0 (%zu particles), accounting "
      "residual %+.4f, %d retries\n",
      name.c_str(), r.maxDrift, r.finalDrift, r.removed, r.particlesRemoved,
      r.finalDrift + r.removed, r.retries);
  ::testing::Test::RecordProperty("maxDrift", std::to_string(r.maxDrift));
  ::testing::Test::RecordProperty("removed", std::to_string(r.removed));
  return r;
}

void expectAccounted(const HardRun& r, double driftBound) {
  EXPECT_LT(r.maxDrift, driftBound + r.removed);
  EXPECT_LT(std::abs(r.finalDrift + r.removed), driftBound + 0.5 * r.removed);
}

}  // namespace

// The dam break at a/8 with maxCo 5 (ten times the tutorial's) and maxDeltaT 0.02: the steps
// are limited by the Courant number alone. Free surface: the column's top and side, 3a, over
// V0 = 2 a^2: B = 3 h / (2 a) = 0.19 (measured: max drift 1.3%, residual 0.01%).
TEST(HardCases, DamBreakAtMaxCo5) {
  CaseRunner c("damBreak", "-maxCo5");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.00714375");  // a/8
  c.setEntry("system/controlDict", "maxCo", "5");
  c.setEntry("system/controlDict", "maxDeltaT", "0.02");
  const HardRun r = run(c, 0.2, "maxCo 5");
  expectAccounted(r, 3.0 / 16);
  EXPECT_EQ(r.particlesRemoved, 0u);
}

// A block of water filling the tank (0.1 m, h = 0.01) thrown at a wall at 20 and 50 m/s,
// and down onto the bed at 50 m/s: it splashes out of the tank, and what leaves the domain is
// counted, not replaced. Free surface: the top, L, over V0 = L H: B = h / H = 0.1
// (measured at 20, 50 and 50 m/s down: residual -1.1%, -0.5%, +0.02%; 44% and 60% of the
// water left, 0% downwards).
TEST(HardCases, JetIntoAWallAt20And50MetresPerSecond) {
  const std::pair<const char*, const char*> jets[] = {
      {"(20 0)", "-jet20"}, {"(50 0)", "-jet50"}, {"(0 -50)", "-jetDown50"}};
  for (const auto& [speed, tag] : jets) {
    CaseRunner c("hydrostaticTank", tag);
    c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
    c.setEntry("system/blockPfemMeshDict", "U", speed);
    c.setEntry("system/controlDict", "endTime", "0.05");
    c.setEntry("system/controlDict", "writeInterval", "0.01");
    const HardRun r = run(c, 0.05, std::string("jet ") + speed);
    expectAccounted(r, 0.1);
  }
}

// A column of a viscosity of 1e6 Pa s (a million times water's) in the dam-break tank: it
// creeps (the viscous time rho a^2 / mu is 3 microseconds, the slump speed rho g a^2 / mu
// is 3e-5 m/s), and the step solver must cope with the viscous term dominating the mass
// by 2 rho / dt against 8 mu / h^2, eight orders of magnitude. B as the dam break's, 0.19
// (measured: max drift 0.27%).
TEST(HardCases, ViscosityOfAMillionPascalSeconds) {
  CaseRunner c("damBreak", "-viscous");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.00714375");
  c.setEntry("constant/transportProperties", "mu", "[1 -1 -1 0 0 0 0] 1e6");
  c.setEntry("system/controlDict", "endTime", "0.1");
  const HardRun r = run(c, 0.1, "mu 1e6");
  expectAccounted(r, 3.0 / 16);
  const CaseState end = readTimeFolder(listTimeFolders(c.dir()).back().path);
  double speed = 0;
  for (std::size_t i = 0; i < end.nodes.size(); ++i) speed = std::max(speed, end.nodes.u[i].norm());
  // Stokes creep: rho g a^2 / mu = 3.2e-5 m/s; ten times that bounds the numerics.
  EXPECT_LT(speed, 10 * 1000 * 9.81 * 0.05715 * 0.05715 / 1e6) << speed;
}

// A tank without its right wall: the water runs off the bed and falls out of the domain.
// The volume correction aims at V0 less what left, so it does not replace the water
// (issue 12, row 14: it did, V = 0.98 V0 with 82% gone). Free surface: the top and the
// open side, L + H: B = h (L + H) / (L H) = 0.2 (measured: 91% left, residual +1.5%).
TEST(HardCases, WaterLeavingThroughAnOpenSide) {
  const auto openSideTank = [](CaseRunner& tank, const char* endTime) {
    tank.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
    tank.setEntry("system/blockPfemMeshDict", "points", "((0 0.15) (0 0) ($L 0))");
    tank.setEntry("system/controlDict", "endTime", endTime);
    tank.setEntry("system/controlDict", "writeInterval", "0.05");
  };
  CaseRunner c("hydrostaticTank", "-openSide");
  openSideTank(c, "0.4");
  const HardRun r = run(c, 0.4, "open side");
  EXPECT_GT(r.removed, 0.3) << "the water did not leave";
  expectAccounted(r, 0.2);

  // The volume that left is restart state: a run restarted at 0.2 s, after 57% had left,
  // ends as the straight run does.
  CaseRunner restarted("hydrostaticTank", "-openSideRestart");
  openSideTank(restarted, "0.2");
  ASSERT_EQ(restarted.run("blockPfemMesh").exitStatus, 0);
  ASSERT_EQ(restarted.run("pfemFoamLikeSolver").exitStatus, 0);
  restarted.setEntry("system/controlDict", "endTime", "0.4");
  const auto second = restarted.run("pfemFoamLikeSolver");
  ASSERT_EQ(second.exitStatus, 0) << second.output;
  EXPECT_EQ(CaseRunner::read(restarted.dir() / "0.4" / "pfem.vtu"),
            CaseRunner::read(c.dir() / "0.4" / "pfem.vtu"));
}

// No gravity: water thrown at a wall at 1 m/s spreads over it with nothing to hold it down.
// Free surface: the top, B = h / H = 0.1 (measured: 9% left, residual +0.8%).
TEST(HardCases, NoGravity) {
  CaseRunner c("hydrostaticTank", "-noGravityJet");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
  c.setEntry("system/blockPfemMeshDict", "U", "(1 0)");
  c.setEntry("constant/g", "value", "(0 0)");
  c.setEntry("system/controlDict", "endTime", "0.1");
  c.setEntry("system/controlDict", "writeInterval", "0.02");
  const HardRun r = run(c, 0.1, "g = 0");
  expectAccounted(r, 0.1);
}

// A layer two particles thick (2 h = 0.01 m over the 0.1 m bed), moving at 0.5 m/s into the
// wall: every particle is on the free surface or the bed. Free surface: the top, L, over
// V0 = 2 h L: B = 1/2 (measured: max drift 5.5%, residual +0.4%).
TEST(HardCases, LayerTwoParticlesThick) {
  CaseRunner c("hydrostaticTank", "-thinLayer");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.005");
  c.setEntry("system/blockPfemMeshDict", "H", "0.01");
  c.setEntry("system/blockPfemMeshDict", "U", "(0.5 0)");
  c.setEntry("system/controlDict", "endTime", "0.2");
  c.setEntry("system/controlDict", "writeInterval", "0.05");
  const HardRun r = run(c, 0.2, "layer 2h");
  expectAccounted(r, 0.5);
}
