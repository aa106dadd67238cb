// The force of water on its walls (src/post/ImpactForce.hpp), from the solver's own time
// folders and its impactForce functions. At rest: on a vertical side 1/2 rho g H^2, on the bed
// rho g H L, on a 45 degree bank 1/2 rho g H^2 / sin 45 normal to it, each within 1% (the
// reaction is exact for water at rest, p linear and tau = 0, so the 1% is the margin for the
// waterline), and on parts of a patch. In motion: a slug's momentum flux rho b v^2, the
// impulse balance of a dam break onto a near wall, the utility's numbers equal to the
// function object's at every step; and the utility's bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <unordered_map>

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
      state, [](std::size_t) { return mu; }, [](std::size_t) { return rho; }, Vector(0, -g),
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

namespace {

// The water's momentum in a time folder, ∫ rho u dA over the mesh: for P1 velocities
// rho A (u_1 + u_2 + u_3)/3 per triangle, which is also Σ m_a u_a with the solver's lumped
// masses m_a (a third of each triangle's rho A to each node). Isolated particles (spray in
// no triangle) carry no mass in the discrete equations and are left out, as there.
Vector momentum(const CaseState& s) {
  Vector sum = Vector::Zero();
  for (const Triangle& t : s.triangles) {
    const double area = triangleArea(s.nodes.x[t[0]], s.nodes.x[t[1]], s.nodes.x[t[2]]);
    sum += rho * area / 3 * (s.nodes.u[t[0]] + s.nodes.u[t[1]] + s.nodes.u[t[2]]);
  }
  return sum;
}

// ∫ f dt over the rows of a table from t = 0 to `until`, trapezoidal between rows; from 0 to
// the first row (the end of the first step: the solver's functions run after each step) the
// first row's value, which is what backward Euler takes over that step.
Vector integral(const std::vector<std::vector<double>>& rows, std::size_t x, std::size_t y,
                double until) {
  Vector sum = Vector::Zero();
  if (rows.empty() || rows[0][0] > until) return sum;
  sum += rows[0][0] * Vector(rows[0][x], rows[0][y]);
  for (std::size_t k = 1; k < rows.size() && rows[k][0] <= until + 1e-12; ++k)
    sum += 0.5 * (rows[k][0] - rows[k - 1][0]) *
           Vector(rows[k][x] + rows[k - 1][x], rows[k][y] + rows[k - 1][y]);
  return sum;
}

void addFunction(const CaseRunner& c, const std::string& entry) {
  std::string control = CaseRunner::read(c.dir() / "system/controlDict");
  control.insert(control.find('{', control.find("functions")) + 1, "\n    " + entry + "\n");
  CaseRunner::write(c.dir() / "system/controlDict", control);
}

// The dam break onto a near wall of the impulse tests: the column of tutorials/damBreak
// (a = 0.05715 m wide, 2a high, h = a/16) in a tank 4a long instead of 8a, so that the surge
// hits the right wall at t = 0.18 s, runs up it and falls back within the 0.4 s run. The
// walls are 7a high (the tutorial's 3a is overtopped at t = 0.23 s, and water that leaves
// the domain takes its momentum with it; so the domain box reaches 1 m, where the default,
// the walls' box grown by a quarter, ends at 0.5 m, which a drop of the run-up passed).
// `walls`: the force on all of them, each step.
void nearWallDamBreak(CaseRunner& c) {
  c.setEntry("system/blockPfemMeshDict", "tankLength", "0.2286");
  c.setEntry("system/blockPfemMeshDict", "tankTop", "0.4");
  const std::filesystem::path solution = c.dir() / "system/pfemSolution";
  CaseRunner::write(solution,
                    CaseRunner::read(solution) + "\ndomain { min (-0.1 -0.1); max (0.33 1.0); }\n");
  c.setEntry("system/controlDict", "endTime", "0.4");
  addFunction(c, "walls { type impactForce; patches (tank); }");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  ASSERT_NE(solver.output.find("particles removed   0 "), std::string::npos) << solver.output;
}

// The momentum balance of the water over the written times of a run (every 0.01 s):
// P(t) - P(0) = ∫ M g dt - ∫ F dt, P from the folders, F each step from `walls`, M = rho V
// each step from the volume audit, both integrated with `integral`. Its largest error at a
// written time, in x relative to the largest horizontal momentum of the water (the surge,
// which the right wall takes), in y relative to the weight's impulse M g T over the run
// (which the bed carries at rest, and the fall and the run-up take from it).
Vector worstImbalance(const CaseRunner& c) {
  const auto force = CaseRunner::table(c.dir() / "postProcessing/walls/0/force.dat");
  const auto volume = CaseRunner::table(c.dir() / "postProcessing/volume/0/volume.dat");
  EXPECT_EQ(force.size(), volume.size());
  const auto times = listTimeFolders(c.dir());
  const Vector P0 = momentum(readTimeFolder(times.front().path));
  double largestP = 0, weightImpulse = 0;
  std::vector<Vector> errors;
  for (const TimeFolder& folder : times) {
    if (folder.value == 0) continue;
    const Vector P = momentum(readTimeFolder(folder.path)) - P0;
    const Vector wall = integral(force, 1, 2, folder.value);
    weightImpulse = rho * integral(volume, 1, 1, folder.value).x() * g;
    errors.push_back(P - (Vector(0, -weightImpulse) - wall));
    largestP = std::max(largestP, std::abs(P.x()));
  }
  Vector worst = Vector::Zero();
  for (const Vector& e : errors) worst = worst.cwiseMax(e.cwiseAbs());
  std::printf(
      "largest P_x %.4f, M g T %.4f N s/m; worst imbalance %.4f (%.2f%%) in x, %.4f "
      "(%.2f%%) in y\n",
      largestP, weightImpulse, worst.x(), 100 * worst.x() / largestP, worst.y(),
      100 * worst.y() / weightImpulse);
  return Vector(worst.x() / largestP, worst.y() / weightImpulse);
}

}  // namespace

// The impulse balance over the run, on freeSlip walls (constant/wallConditions): within 2%
// in x and y at every written time. Measured 1.3% and 1.4%. What the balance does not hold
// exactly, the force being the reaction of each step's momentum rows (which the next test
// checks to 0.2%): P^{n+1} - P^n is Σ m (u^{n+1} - u^n) plus Σ (m^{n+1} - m^n) u^n, the
// lumped masses redistributed as the triangles deform (the continuity equation holds per
// node patch, not per triangle) and as the remesher triangulates afresh (with merged and
// inserted particles, the P1 field's ∫ rho u changes); spray that leaves the mesh or lands
// takes or brings momentum with no force; particles that the motion's guard holds off a
// wall lose their velocity into it; the trapezoidal rule differs from backward Euler's
// step-end value by half a step's change of F, which telescopes to almost nothing. On these
// walls the element stress of the wall triangles alone (the force before the reaction)
// does about as well, 1.6% and 1.4%; the next test tells the two apart.
TEST(ImpactForce, ImpulseBalanceOfADamBreakOnFreeSlipWalls) {
  CaseRunner c("damBreak", "-impulseFreeSlip");
  CaseRunner::write(c.dir() / "constant/wallConditions", "tank { type freeSlip; }\n");
  nearWallDamBreak(c);
  const Vector worst = worstImbalance(c);
  EXPECT_LT(worst.x(), 0.02);
  EXPECT_LT(worst.y(), 0.02);
}

// On the tutorial's noSlip walls the remeshing loses more: each new triangulation gives the
// held wall nodes a share of the water beside them (a third of each wall triangle's mass),
// and its momentum goes with no force in the equations: the discrete stand-in for the
// wall's shear in the layer the mesh cannot resolve (mu = 1e-3 Pa s, h = 3.6 mm). Over this
// run that is about 10% of the largest horizontal momentum (0.31 N s/m of it at remeshes,
// 0.08 as the triangles deform), and only 1.6% of the weight's impulse. So what this test
// checks of the force is what it is responsible for: written every step, the momentum each
// step takes from the water, Σ m_a^{n+1} (u_a^{n+1} - u_a^n) (particles matched by node id;
// the masses of the step's mesh), summed over the run equals ∫ (M g - F) dt with the
// step-end values backward Euler uses, within 1% of the run's scales. What is not exact:
// the solver's tolerance, the merged particles (whose u^n is their mean, not the
// survivor's own velocity, taken here), the inserted ones (left out), the guard.
// Measured: 0.16% in x, 0.04% in y; the element stress alone misses by 4.8% and 3.6%. The
// folders' balance holds in y within 2% (measured 1.6%). And the same folders give the
// utility the function object's numbers, at every step of this dynamic run.
TEST(ImpactForce, ImpulseOfEachStepIsTheMomentumItTakesFromTheWaterOnNoSlipWalls) {
  CaseRunner c("damBreak", "-impulseNoSlip");
  c.setEntry("system/controlDict", "writeControl", "timeStep");
  c.setEntry("system/controlDict", "writeInterval", "1");
  nearWallDamBreak(c);
  const auto force = CaseRunner::table(c.dir() / "postProcessing/walls/0/force.dat");
  const auto times = listTimeFolders(c.dir());
  ASSERT_EQ(times.size(), force.size() + 1);  // 0/ and one folder per step
  Vector taken = Vector::Zero(), impulse = Vector::Zero(), remeshed = Vector::Zero();
  double largestP = 0, weightImpulse = 0;
  const Vector P0 = momentum(readTimeFolder(times[0].path));
  CaseState before = readTimeFolder(times[0].path);
  for (std::size_t k = 1; k < times.size(); ++k) {
    CaseState after = readTimeFolder(times[k].path);
    const auto& row = force[k - 1];  // time Fx Fy Fn Ft, at the end of step k
    ASSERT_NEAR(row[0], after.time, 1e-9 * after.time);
    std::unordered_map<std::int64_t, std::size_t> previous;
    for (std::size_t a = 0; a < before.nodes.size(); ++a) previous[before.nodes.id[a]] = a;
    std::vector<double> mass(after.nodes.size(), 0.0);
    double M = 0;
    for (const Triangle& t : after.triangles) {
      const double m =
          rho * triangleArea(after.nodes.x[t[0]], after.nodes.x[t[1]], after.nodes.x[t[2]]) / 3;
      for (const int v : t) mass[std::size_t(v)] += m;
      M += 3 * m;
    }
    Vector step = Vector::Zero();
    for (std::size_t a = 0; a < after.nodes.size(); ++a)
      if (const auto found = previous.find(after.nodes.id[a]); found != previous.end())
        step += mass[a] * (after.nodes.u[a] - before.nodes.u[found->second]);
    const double dt = after.time - before.time;
    taken += step;
    impulse += dt * (Vector(0, -M * g) - Vector(row[1], row[2]));
    weightImpulse += dt * M * g;
    const Vector P = momentum(after) - P0;
    remeshed = P - taken;
    largestP = std::max(largestP, std::abs(P.x()));
    before = std::move(after);
  }
  const Vector error = taken - impulse;
  std::printf(
      "the steps took (%.4f %.4f) N s/m, gravity less the walls gave (%.4f %.4f): "
      "%.3f%% of the largest P_x %.4f, %.3f%% of M g T %.4f; the masses' "
      "redistribution (remeshing, deformation) changed P by (%.4f %.4f)\n",
      taken.x(), taken.y(), impulse.x(), impulse.y(), 100 * std::abs(error.x()) / largestP,
      largestP, 100 * std::abs(error.y()) / weightImpulse, weightImpulse, remeshed.x(),
      remeshed.y());
  EXPECT_LT(std::abs(error.x()), 0.01 * largestP);
  EXPECT_LT(std::abs(error.y()), 0.01 * weightImpulse);
  EXPECT_LT(worstImbalance(c).y(), 0.02);

  // computeImpactForce on the written folders: the function object's numbers, every step.
  const auto utility = c.run("computeImpactForce", "-patch tank");
  ASSERT_EQ(utility.exitStatus, 0) << utility.output;
  const auto folders = CaseRunner::table(c.dir() / "postProcessing/impactForce_tank/0/force.dat");
  ASSERT_EQ(folders.size(), times.size());
  const double scale = CaseRunner::maxAbs(force, 2);
  for (std::size_t k = 1; k < folders.size(); ++k)
    for (int j = 0; j < 5; ++j)
      EXPECT_NEAR(folders[k][j], force[k - 1][j], 1e-9 * scale) << "t = " << folders[k][0];
}

// A water slug hitting a wall, without gravity: a block of water b = 0.02 m thick and
// L = 8b long, moving at v = 1 m/s, hits a vertical wall broadside and turns into two wall
// jets, up and down. While water keeps arriving, the wall takes the slug's momentum flux,
// F = rho b v^2 = 20 N/m (momentum balance on a control volume around the wall: the jets
// leave along it with no normal momentum). The quasi-steady part is the window from 2 b/v
// after the first contact (the impact's spike and the time for the stagnation flow to set
// up over the slug's thickness) to 3 b/v before the slug's tail reaches the wall (the
// stagnation pressure reaches a few b upstream: a slug 6b long, whose window ended 2 b/v
// before, was 12% low over that window's last 0.02 s), contact + [0.04, 0.10] s here. The
// mean force over the window is within 5% of rho b v^2. The wall pressure of the PFEM flow
// scatters from step to step (remeshing at the stagnation point and where the jets turn),
// so the mean, not each sample, is the measure; its impulse is what a wall must absorb.
// The PFEM flow itself loses momentum at the noSlip wall (each remesh gives the held wall
// nodes a third of their triangles' mass, whose momentum goes with no force: see
// ImpulseOfEachStep...), a loss of first order in h: the mean was 6.6% low at h = b/10,
// 3.3% at b/16 (the element stress alone: 10% low at b/10). Hence h = b/16, which runs in
// about 15 s.
TEST(ImpactForce, SlugOnAWallCarriesItsMomentumFlux) {
  CaseRunner c("hydrostaticTank", "-slug");
  constexpr double b = 0.02, v = 1.0, L = 8 * b, gap = 0.01;  // the slug ends 0.01 m off the wall
  CaseRunner::write(c.dir() / "system/blockPfemMeshDict", R"(
spacing 0.00125;  // b/16
walls { wall { type wall; points ((0.2 -0.3) (0.2 0.3)); } }  // the fluid on its left
bodies { slug { material water; shape box; min (0.03 -0.01); max (0.19 0.01); U (1 0); } }
)");
  c.setEntry("constant/g", "value", "(0 0)");
  const double contact = gap / v, from = contact + 2 * b / v, to = contact + L / v - 3 * b / v;
  c.setEntry("system/controlDict", "endTime", "0.11");
  c.setEntry("system/controlDict", "writeInterval", "0.11");
  std::string control = CaseRunner::read(c.dir() / "system/controlDict");
  control = control.substr(0, control.find("functions")) +
            "functions { slugForce { type impactForce; patches (wall); } }\n";
  CaseRunner::write(c.dir() / "system/controlDict", control);
  // The domain holds the jets along the wall (its default, the walls' box grown by a quarter,
  // would be a sliver around the wall).
  CaseRunner::write(c.dir() / "system/pfemSolution",
                    CaseRunner::read(c.dir() / "system/pfemSolution") +
                        "domain { min (0 -0.4); max (0.3 0.4); }\n");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  const auto force = CaseRunner::table(c.dir() / "postProcessing/slugForce/0/force.dat");
  const double flux = rho * b * v * v;
  std::vector<std::vector<double>> window;
  for (const auto& row : force)
    if (row[0] >= from && row[0] <= to) window.push_back(row);
  ASSERT_GT(window.size(), 40u);
  // The mean over the window: ∫ F dt / (t_last - t_first), trapezoidal.
  const Vector impulse =
      integral(window, 1, 2, to) - window[0][0] * Vector(window[0][1], window[0][2]);
  const double span = window.back()[0] - window.front()[0];
  std::printf("slug: mean Fx %.4f Fy %.4f N/m over [%.3f, %.3f] s (rho b v^2 = %.4g)\n",
              impulse.x() / span, impulse.y() / span, from, to, flux);
  EXPECT_NEAR(impulse.x() / span, flux, 0.05 * flux);
  EXPECT_NEAR(impulse.y() / span, 0.0, 0.05 * flux);  // the two jets are mirror images
}

// Bad input to computeImpactForce: a clear error naming the option or the file and key and
// what was expected, exit status 1, and the results of an earlier run left byte for byte,
// even with -overwrite (every check comes before the first output folder is touched).
TEST(ImpactForce, UtilityRefusesBadInputAndLeavesResultsAsTheyWere) {
  CaseRunner c("hydrostaticTank", "-badForce");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.02");
  c.setEntry("system/controlDict", "endTime", "0.2");
  addFunction(c, "wallForce { type impactForce; patches (tank); }");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  ASSERT_EQ(c.run("pfemFoamLikeSolver").exitStatus, 0);
  ASSERT_EQ(c.run("computeImpactForce", "-patch tank").exitStatus, 0);
  namespace fs = std::filesystem;
  const auto results = [&] {  // every file under postProcessing/, with its bytes
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(c.dir() / "postProcessing"))
      if (e.is_regular_file()) files[e.path().string()] = CaseRunner::read(e.path());
    return files;
  };
  const auto before = results();
  ASSERT_GE(before.size(), 3u);  // volume, wallForce, impactForce_tank
  const std::string control = CaseRunner::read(c.dir() / "system/controlDict");
  const auto refused = [&](const std::string& arguments, const std::vector<std::string>& says) {
    const auto r = c.run("computeImpactForce", arguments + " -overwrite");
    EXPECT_EQ(r.exitStatus, 1) << arguments << "\n" << r.output;
    for (const std::string& s : says)
      EXPECT_NE(r.output.find(s), std::string::npos) << arguments << ": " << s << "\n" << r.output;
    EXPECT_EQ(results(), before) << arguments;
  };

  // An unknown patch: the option, the nearest name, the case's patches.
  refused("-patch tnk", {"-patch tnk: no patch 'tnk' (did you mean 'tank'?)", "patches are: tank"});
  // A time range with no folders: what there is.
  refused("-patch tank -time 5:6",
          {"-time '5:6' selects none of the 3 time folders", "case's times, 0 to 0.2"});
  // A part of a patch with no wall segment, from controlDict: file, line, key and the
  // patch's segments.
  for (const auto& [entry, says] : std::vector<std::pair<std::string, std::string>>{
           {"segments (500 600);",
            "in 'functions/part/segments': no segment (500 600) in "
            "patch 'tank', which has 21 segments; expected (first last) "
            "within 0 to 20"},
           {"box { min (5 5); max (6 6); }",
            "in 'functions/part/box': no segment of patch 'tank' has its middle in the box; "
            "expected a box that meets the patch, whose segments 0 to 20 span (0 0) to (0.1 "
            "0.15)"}}) {
    std::string text = control;
    text.insert(text.find('{', text.find("functions")) + 1,
                "\n    part { type impactForce; patches (tank); " + entry + " }\n");
    CaseRunner::write(c.dir() / "system/controlDict", text);
    refused("", {"system/controlDict:", says});
  }
  CaseRunner::write(c.dir() / "system/controlDict", control);
  EXPECT_EQ(c.run("computeImpactForce", "-overwrite").exitStatus, 0);  // the case is sound
}
