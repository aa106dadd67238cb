// Water at rest beside walls off the particle lattice (tutorials/slopingTank and variants):
// banks at 30, 45, 60 and 75 degrees, a circular bowl, a rectangular tank rotated 10 degrees
// against the axes, and a reservoir at full scale. For 1 s: max |u| < 1e-3 sqrt(g H), |p - rho g (H
// - y)| < 1% of rho g H at every particle, no particle removed, no wall correction, no step
// retried, and a raw volume drift (volume correction off) below 0.1%; the initial mesh covers the
// water's polygon to within 1%, has no sliver, and no particle below the surface is a free-surface
// particle, at t = 0 or in any later folder (after the remeshes).
//
// The tolerances are those of tests/validation/test_HydrostaticTank.cpp. A P1/P1 scheme whose
// stabilization vanishes on the hydrostatic state is exact here on any mesh, provided the
// free surface (p = 0) is only where the surface is, and ends on each wall at its own level;
// what the tests guard is exactly that, so the measured errors are at round-off (1e-12).
// The last test is moving water on a slope: a dam break onto a 30 degree ramp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "geometry/Polygon.hpp"
#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "mesh/RemeshCriterion.hpp"
#include "post/VolumeAudit.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {

constexpr double rho = 1000, g = 9.81, H = 0.1, spacing = 0.005;

struct Geometry {
  std::vector<std::pair<std::string, std::vector<Vector>>> walls;  // name, polyline
  Polygon water;                                                   // below y = depth
  double depth = H, h = spacing;                                   // [m]
  std::vector<double> gauges;  // wave gauges' x, at least the first one wet
};

std::string point(const Vector& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.15g %.15g)", p.x(), p.y());
  return text;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", value);
  return text;
}

std::string points(const std::vector<Vector>& list) {
  std::string s;
  for (const Vector& p : list) s += point(p) + " ";
  return s;
}

// Where the polyline crosses y = H (on its segment from a to b).
Vector atWaterLevel(const Vector& a, const Vector& b) {
  return a + (H - a.y()) / (b.y() - a.y()) * (b - a);
}

// A vertical left wall, a bed 0.1 m long, and a bank rising at theta up to 0.15 m.
Geometry bank(double degrees) {
  const double run = 1.0 / std::tan(degrees * M_PI / 180);
  const Vector toe(0.1, 0);
  Geometry geometry;
  geometry.walls = {{"left", {{0, 0.15}, {0, 0}}},
                    {"bed", {{0, 0}, toe}},
                    {"bank", {toe, toe + Vector(0.15 * run, 0.15)}}};
  geometry.water = {{0, 0}, toe, toe + Vector(H * run, H), {0, H}};
  geometry.gauges = {0.05, 0.1 + 0.5 * H * run, 0.1 + H * run - spacing};
  return geometry;
}

// The lower half of a circle of radius 0.15 m (48 segments), filled to H.
Geometry bowl() {
  const double radius = 0.15;
  std::vector<Vector> arc;
  for (int k = 0; k <= 48; ++k) {
    const double angle = M_PI + M_PI * k / 48;
    arc.emplace_back(radius * std::cos(angle), radius + radius * std::sin(angle));
  }
  Geometry geometry;
  geometry.walls = {{"bowl", arc}};
  std::size_t first = 0, last = arc.size() - 1;
  while (arc[first].y() >= H) ++first;
  while (arc[last].y() >= H) --last;
  geometry.water.push_back(atWaterLevel(arc[first - 1], arc[first]));
  for (std::size_t k = first; k <= last; ++k) geometry.water.push_back(arc[k]);
  geometry.water.push_back(atWaterLevel(arc[last], arc[last + 1]));
  geometry.gauges = {0.0, 0.1};
  return geometry;
}

// A tank 0.1 m wide and 0.15 m high, turned 10 degrees counter-clockwise about its lower
// left corner: the bed slopes, the left side leans away from the water, the right side
// over it.
Geometry rotatedTank(double degrees) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  auto turned = [&](double x, double y) { return Vector(c * x - s * y, s * x + c * y); };
  const Vector topLeft = turned(0, 0.15), bottomLeft = turned(0, 0);
  const Vector bottomRight = turned(0.1, 0), topRight = turned(0.1, 0.15);
  Geometry geometry;
  geometry.walls = {{"tank", {topLeft, bottomLeft, bottomRight, topRight}}};
  geometry.water = {bottomLeft, bottomRight, atWaterLevel(bottomRight, topRight),
                    atWaterLevel(bottomLeft, topLeft)};
  geometry.gauges = {0.02, 0.05};
  return geometry;
}

// wallConditions: the text of constant/wallConditions (none: every wall noSlip).
void expectStillWater(const Geometry& geometry, const std::string& tag,
                      const std::string& wallConditions = "") {
  CaseRunner c("slopingTank", tag);
  if (!wallConditions.empty())
    CaseRunner::write(c.dir() / "constant/wallConditions", wallConditions);
  const double depth = geometry.depth;
  std::string walls;
  for (const auto& [name, line] : geometry.walls)
    walls += "    " + name + " { type wall; points (" + points(line) + "); }\n";
  CaseRunner::write(c.dir() / "system/blockPfemMeshDict",
                    "spacing " + number(geometry.h) + ";\nwalls\n{\n" + walls +
                        "}\nbodies\n{\n    water { material water; shape polygon; points (" +
                        points(geometry.water) + "); }\n}\n");
  // The case's own functions: its wave gauges, and the force of the water on all its walls.
  std::string gaugeList, patches;
  for (double x : geometry.gauges) gaugeList += number(x) + " ";
  for (const auto& wall : geometry.walls) patches += wall.first + " ";
  std::string control = CaseRunner::read(c.dir() / "system/controlDict");
  control = control.substr(0, control.find("functions")) +
            "functions\n{\n    gauges { type surfaceElevation; material water; x (" + gaugeList +
            "); }\n    walls { type impactForce; patches (" + patches + "); }\n}\n";
  CaseRunner::write(c.dir() / "system/controlDict", control);
  const auto mesh = c.run("blockPfemMesh");
  ASSERT_EQ(mesh.exitStatus, 0) << mesh.output;

  // The initial state: the polygon's area, no sliver, the free surface at the surface only.
  const CaseState initial = readTimeFolder(c.dir() / "0");
  EXPECT_NEAR(materialAreas(initial.nodes, initial.triangles)[0] / polygonArea(geometry.water), 1.0,
              0.01);
  double worst = 1;
  for (const Triangle& t : initial.triangles)
    worst = std::min(
        worst, shapeQuality(initial.nodes.x[t[0]], initial.nodes.x[t[1]], initial.nodes.x[t[2]]));
  // A right triangle of legs h has 0.87; where the layer along a wall meets the lattice the
  // worst triangles of these cases have 0.61-0.70; a sliver would be below 0.3.
  EXPECT_GT(worst, 0.3);

  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  EXPECT_NE(solver.output.find("(0 step retries)"), std::string::npos) << solver.output;
  EXPECT_NE(solver.output.find("particles removed   0 "), std::string::npos) << solver.output;
  EXPECT_NE(solver.output.find("wall corrections 0;"), std::string::npos) << solver.output;

  const auto times = listTimeFolders(c.dir());
  ASSERT_EQ(times.size(), 11u);  // 0, 0.1, ..., 1
  for (const TimeFolder& folder : times) {
    const CaseState state = readTimeFolder(folder.path);
    double speed = 0, pressureError = 0;
    int freeBelowSurface = 0;
    for (std::size_t i = 0; i < state.nodes.size(); ++i) {
      if (state.nodes.isWall(i)) continue;
      const double y = state.nodes.x[i].y();
      speed = std::max(speed, state.nodes.u[i].norm());
      pressureError = std::max(pressureError, std::abs(state.nodes.p[i] - rho * g * (depth - y)));
      if ((state.nodes.flags[i] & NodeFlag::freeSurface) && y < depth - 1e-9 * depth)
        ++freeBelowSurface;
    }
    EXPECT_EQ(freeBelowSurface, 0) << "t = " << folder.name;
    EXPECT_LT(speed, 1e-3 * std::sqrt(g * depth)) << "t = " << folder.name;
    if (folder.value > 0) {  // 0/ holds no pressure yet
      EXPECT_LT(pressureError, 0.01 * rho * g * depth) << "t = " << folder.name;
    }
  }

  const auto volume = CaseRunner::table(c.dir() / "postProcessing/volume/0/volume.dat");
  ASSERT_FALSE(volume.empty());
  EXPECT_LT(CaseRunner::maxAbs(volume, 2), 1e-3);

  // The wave gauges read H within h/4 at every step (the first is wet in every case).
  const auto gauges = CaseRunner::table(c.dir() / "postProcessing/gauges/0/elevation.dat");
  ASSERT_FALSE(gauges.empty());
  for (const auto& row : gauges) {
    ASSERT_TRUE(std::isfinite(row[1])) << "the gauge over the bed is dry at t = " << row[0];
    for (std::size_t k = 1; k < row.size(); ++k) {
      if (std::isfinite(row[k])) {
        EXPECT_NEAR(row[k], depth, 0.25 * geometry.h) << "t = " << row[0];
      }
    }
  }

  // The walls carry the water's weight, rho g V per unit width, and no net sideways force.
  const double weight = rho * g * materialAreas(initial.nodes, initial.triangles)[0];
  const auto force = CaseRunner::table(c.dir() / "postProcessing/walls/0/force.dat");
  ASSERT_FALSE(force.empty());
  for (const auto& row : force) {  // time Fx Fy Fn Ft
    EXPECT_NEAR(row[2], -weight, 0.01 * weight) << "t = " << row[0];
    EXPECT_NEAR(row[1], 0.0, 0.01 * weight) << "t = " << row[0];
  }
}

// The section of Gilbert Inlet (Lituya Bay) at full scale: 122 m of water between a 45
// degree slide ramp and a 45 degree headland 1342 m apart at the surface, h = 8 m (2300
// particles): nothing in the treatment of walls may depend on the laboratory's scale
// (rho g H = 1.2 MPa here).
Geometry reservoir() {
  Geometry geometry;
  const double depth = 122, toe = 122, bedEnd = 1220;
  geometry.walls = {{"ramp", {{-400, 522}, {toe, 0}}},
                    {"bed", {{toe, 0}, {bedEnd, 0}}},
                    {"headland", {{bedEnd, 0}, {bedEnd + 600, 600}}}};
  geometry.water = {{toe, 0}, {bedEnd, 0}, {bedEnd + depth, depth}, {0, depth}};
  geometry.depth = depth;
  geometry.h = 8;
  geometry.gauges = {300, 700, 1300};
  return geometry;
}

}  // namespace

TEST(SlopingWalls, StillWaterBesideA30DegreeBank) { expectStillWater(bank(30), "30"); }
TEST(SlopingWalls, StillWaterBesideA45DegreeBank) { expectStillWater(bank(45), "45"); }
TEST(SlopingWalls, StillWaterBesideA60DegreeBank) { expectStillWater(bank(60), "60"); }
TEST(SlopingWalls, StillWaterBesideA75DegreeBank) { expectStillWater(bank(75), "75"); }
TEST(SlopingWalls, StillWaterInACircularBowl) { expectStillWater(bowl(), "bowl"); }
TEST(SlopingWalls, StillWaterInATankRotated10Degrees) {
  expectStillWater(rotatedTank(10), "rotated");
}
// The same with slip walls (doc/theory.md, "Boundary conditions"): water at rest presses
// only normally on its walls, so u.n = 0 with a free or frictional tangential velocity
// leaves the hydrostatic state exact, on straight, sloping and curved walls alike.
TEST(SlopingWalls, StillWaterBesideA45DegreeBankWithSlipWalls) {
  expectStillWater(bank(45), "45slip",
                   "\"(left|bed)\" { type freeSlip; }\nbank { type slip; beta 1e-3; tau0 10; }\n");
}
TEST(SlopingWalls, StillWaterInACircularBowlWithFreeSlip) {
  expectStillWater(bowl(), "bowlFreeSlip", "bowl { type freeSlip; }\n");
}
TEST(SlopingWalls, StillWaterInATankRotated10DegreesWithSlip) {
  expectStillWater(rotatedTank(10), "rotatedSlip", "tank { type slip; beta 0.01; }\n");
}

// Moving water on a slope: the damBreak column (a = 0.05715 m, h = a/16) released against
// the left wall of a tank whose bed ends 4a from it in a ramp rising at 30 degrees. The run
// must lose no particle at a wall and retry few steps (measured: 10 of 546, none removed at a
// wall, 1 spray particle leaving the domain), and the water must climb the ramp. Its highest
// meshed particle over the ramp (the `runup` function: spray counts while it is in the mesh)
// reached 0.230 m at t = 0.43 s, the continuous water's front 0.176 m, against the energy
// bound v^2/(2 g) = 0.159 m of the front's speed v = 1.77 m/s at the toe: the water behind the
// front pushes it past the bound of a lone particle. Half the bound is what a front stopped
// by the no-slip ramp would fall short of.
TEST(SlopingWalls, DamBreakClimbsA30DegreeRamp) {
  const double a = 0.05715, toe = 4 * a, top = 4 * a;
  const Vector crest(toe + top / std::tan(M_PI / 6), top);
  CaseRunner c("damBreak", "ramp");
  CaseRunner::write(c.dir() / "system/blockPfemMeshDict",
                    "spacing " + number(a / 16) + ";\nwalls\n{\n    tank { type wall; points (" +
                        points({{0, top}, {0, 0}, {toe, 0}, crest}) +
                        "); }\n}\nbodies\n{\n    column { material water; shape box; min (0 0); "
                        "max " +
                        point({a, 2 * a}) + "; }\n}\n");
  c.setEntry("system/controlDict", "endTime", "0.6");
  std::string control = CaseRunner::read(c.dir() / "system/controlDict");
  const std::size_t functions = control.find("functions");
  ASSERT_NE(functions, std::string::npos);
  control.insert(control.find('{', functions) + 1,
                 "\n    runup { type runup; material water; region { min " + point({toe, -1}) +
                     "; max (10 10); } }\n");
  CaseRunner::write(c.dir() / "system/controlDict", control);
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  long steps = 0, retries = 0;
  std::size_t removed = 0, leftDomain = 0, atWalls = 0;
  const std::size_t end = solver.output.find("End of run");
  ASSERT_NE(end, std::string::npos);
  ASSERT_EQ(std::sscanf(solver.output.c_str() + solver.output.find("after", end),
                        "after %ld steps (%ld step retries)", &steps, &retries),
            2);
  ASSERT_EQ(std::sscanf(solver.output.c_str() + solver.output.find("particles removed", end),
                        "particles removed %zu (%zu left the domain, %zu met a wall node)",
                        &removed, &leftDomain, &atWalls),
            3);
  EXPECT_EQ(atWalls, 0u) << solver.output;
  EXPECT_LE(leftDomain, 2u);  // spray, 0.4% of the 512 particles
  EXPECT_LE(retries, steps / 20) << solver.output;

  // The front's speed when it reaches the toe: a straight line through the last 0.02 s.
  const auto front = CaseRunner::table(c.dir() / "postProcessing/front/0/front.dat");
  std::size_t atToe = 0;
  while (atToe < front.size() && front[atToe][1] < toe) ++atToe;
  ASSERT_LT(atToe, front.size());
  double st = 0, sx = 0, stt = 0, stx = 0, n = 0;
  for (const auto& row : front)
    if (row[0] > front[atToe][0] - 0.02 && row[0] <= front[atToe][0]) {
      st += row[0], sx += row[1], stt += row[0] * row[0], stx += row[0] * row[1], ++n;
    }
  const double speed = (n * stx - st * sx) / (n * stt - st * st);
  const auto runup = CaseRunner::table(c.dir() / "postProcessing/runup/0/runup.dat");
  ASSERT_FALSE(runup.empty());
  const double highest = runup.back()[2];  // time elevation maximum timeOfMaximum
  const double bound = speed * speed / (2 * g);
  std::printf(
      "front speed at the toe %.3f m/s, highest run-up %.4f m at t = %.3f s, "
      "v^2/(2g) %.4f m\n",
      speed, highest, runup.back()[3], bound);
  EXPECT_GT(highest, 0.5 * bound);

  // probeRunup on the written folders runs the same function: at each written time the
  // elevation the solver recorded after that step.
  const auto probe = c.run("probeRunup", "-overwrite -time 0.1:0.6");
  ASSERT_EQ(probe.exitStatus, 0) << probe.output;
  EXPECT_NE(probe.output.find("runup: maximum run-up"), std::string::npos) << probe.output;
  const auto written = CaseRunner::table(c.dir() / "postProcessing/runup/0.1/runup.dat");
  ASSERT_GE(written.size(), 50u);
  for (const auto& row : written) {
    const auto same = std::find_if(runup.begin(), runup.end(),
                                   [&](const auto& r) { return std::abs(r[0] - row[0]) < 1e-9; });
    ASSERT_NE(same, runup.end()) << row[0];
    EXPECT_EQ(row[1], (*same)[1]) << "t = " << row[0];
  }
}

TEST(SlopingWalls, StillWaterInAReservoirAtFullScale) {
  expectStillWater(reservoir(), "reservoir");
}
