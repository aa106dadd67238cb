// Slip walls (constant/wallConditions; doc/theory.md, "Boundary conditions") against closed
// forms, with a Newtonian fluid run through blockPfemMesh and the solver.
//
// * A film on a slip wall (paper eq. 4): a layer of thickness H of a viscous fluid
//   (rho 1000, mu 100 Pa s) on a plane inclined at theta = 10 degrees, run in the frame of
//   the plane (a horizontal wall, gravity turned by theta). Far from its ends the steady
//   profile is u(y) = u_b + (rho g sin(theta) / mu)(H y - y^2/2) with the slip velocity
//   u_b = beta (rho g H sin(theta) - tau0) where that is positive, else 0 (stick). The film
//   is 3 m long and H = 0.1 m thick, 10 particles across (h = 0.01 m); at t = 0.5 s (six
//   times the slowest viscous time, H^2/(nu (k H)^2) = 0.09 s for beta mu = H/2) its middle
//   0.3 m is steady and uniform (the ends' disturbance has spread about 0.3 m). P1 elements
//   across a parabolic profile are nodally exact in 1D, so what is left is the lumped mass
//   and body force at the wall and the PFEM mesh: measured 0.6% for the profile, 0.4% for
//   u_b; the tests ask for 2%.
// * A block on a frictionless (freeSlip) wall sliding down a 20 degree incline (a sloping
//   polyline): its mean velocity along the incline is g sin(theta) t (no tangential force
//   acts on it). Measured within 0.2% at h = 0.005 m; remeshing makes and drops triangles at
//   its front and back, an exchange of momentum of order h, so the test asks for 1%.
// * beta -> 0 gives the noSlip profile, beta -> infinity the freeSlip acceleration, without
//   a singular matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {

constexpr double rho = 1000, g = 9.81, mu = 100;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", value);
  return text;
}

std::string point(const Vector& p) { return "(" + number(p.x()) + " " + number(p.y()) + ")"; }

// A case of one wall `slope` from `start` to `end` (the fluid on its left), one body
// polygon, gravity `gravity`, the given wall condition, run to endTime.
void writeCase(const CaseRunner& c, const Vector& start, const Vector& end,
               const std::vector<Vector>& body, double spacing, const Vector& gravity,
               const std::string& wallCondition, double endTime) {
  std::string polygon;
  for (const Vector& p : body) polygon += point(p) + " ";
  CaseRunner::write(c.dir() / "system/blockPfemMeshDict",
                    "spacing " + number(spacing) + ";\nwalls { slope { type wall; points (" +
                        point(start) + " " + point(end) +
                        "); } }\nbodies { mass { material water; shape polygon; points (" +
                        polygon + "); } }\n");
  CaseRunner::write(c.dir() / "constant/g",
                    "dimensions [0 1 -2 0 0 0 0];\nvalue " + point(gravity) + ";\n");
  CaseRunner::write(c.dir() / "constant/transportProperties",
                    "phases (water);\nwater { transportModel Newtonian; rho [1 -3 0 0 0 0 0] "
                    "1000; mu [1 -1 -1 0 0 0 0] " +
                        number(mu) + "; }\n");
  CaseRunner::write(c.dir() / "constant/wallConditions", "slope { " + wallCondition + " }\n");
  CaseRunner::write(c.dir() / "system/controlDict",
                    "application pfemFoamLikeSolver;\nstartFrom latestTime;\nstartTime 0;\n"
                    "stopAt endTime;\nendTime " +
                        number(endTime) +
                        ";\ndeltaT 0.001;\nwriteControl adjustableRunTime;\nwriteInterval " +
                        number(endTime / 5) +
                        ";\ntimePrecision 6;\nadjustTimeStep yes;\nmaxCo 0.5;\nmaxDeltaT 0.01;\n");
  const Vector low = start.cwiseMin(end) - Vector(1, 1), high = start.cwiseMax(end) + Vector(1, 1);
  CaseRunner::write(c.dir() / "system/pfemSolution",
                    "remeshing { alpha 1.3; }\nnonlinear { tolerance 1e-5; }\n"
                    "volumeCorrection { active yes; relaxationSteps 3; }\ndomain { min " +
                        point(low) + "; max " + point(high) + "; }\n");
}

struct FilmResult {
  double thickness = 0;     // H: the highest particle in the middle
  double slip = 0;          // mean u_x of the wetted wall nodes in the middle
  double profileError = 0;  // max |u - u_exact| / max u_exact over the particles there
  double normalSpeed = 0;   // max |u_y| there
};

// The film of the header with the wall condition `condition`; u_b(H) the slip velocity the
// closed form gives.
FilmResult runFilm(const std::string& tag, const std::string& condition,
                   double (*slipVelocity)(double H)) {
  const double theta = 10 * M_PI / 180, length = 3, H = 0.1;
  CaseRunner c("damBreak", tag);
  writeCase(c, Vector(-0.5, 0), Vector(length + 2, 0), {{0, 0}, {length, 0}, {length, H}, {0, H}},
            0.01, g * Vector(std::sin(theta), -std::cos(theta)), condition, 0.5);
  const auto mesh = c.run("blockPfemMesh");
  EXPECT_EQ(mesh.exitStatus, 0) << mesh.output;
  const auto solver = c.run("pfemFoamLikeSolver");
  EXPECT_EQ(solver.exitStatus, 0) << solver.output;
  FilmResult r;
  if (solver.exitStatus != 0) return r;
  const CaseState s = readTimeFolder(c.dir() / "0.5");
  double low = 1e300, high = -1e300;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (!s.nodes.isWall(i))
      low = std::min(low, s.nodes.x[i].x()), high = std::max(high, s.nodes.x[i].x());
  const double middle = 0.5 * (low + high);
  auto inMiddle = [&](std::size_t i) { return std::abs(s.nodes.x[i].x() - middle) < 0.15; };
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (!s.nodes.isWall(i) && inMiddle(i)) r.thickness = std::max(r.thickness, s.nodes.x[i].y());
  const double shear = rho * g * std::sin(theta) / mu, ub = slipVelocity(r.thickness);
  const double top = ub + shear * r.thickness * r.thickness / 2;
  int wallNodes = 0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (!inMiddle(i)) continue;
    if (s.nodes.isWall(i)) {
      r.slip += s.nodes.u[i].x();
      ++wallNodes;
      continue;
    }
    const double y = s.nodes.x[i].y();
    r.profileError =
        std::max(r.profileError,
                 std::abs(s.nodes.u[i].x() - (ub + shear * (r.thickness * y - y * y / 2))) / top);
    r.normalSpeed = std::max(r.normalSpeed, std::abs(s.nodes.u[i].y()));
  }
  r.slip /= std::max(wallNodes, 1);
  std::printf("%s: H %.5f m, u_b %.5f m/s (closed form %.5f), profile error %.4f of %.4f m/s\n",
              tag.c_str(), r.thickness, r.slip, ub, r.profileError, top);
  return r;
}

constexpr double beta = 5e-4;
double tauWall(double H) { return rho * g * H * std::sin(10 * M_PI / 180); }

}  // namespace

TEST(SlipWalls, FilmOnASlipWallHasTheNavierSlipProfile) {
  const FilmResult r =
      runFilm("slip", "type slip; beta 5e-4; tau0 0;", [](double H) { return beta * tauWall(H); });
  EXPECT_LT(r.profileError, 0.02);
  EXPECT_NEAR(r.slip / (beta * tauWall(r.thickness)), 1.0, 0.02);
  // The film's middle thins slowly while its ends spread: a small velocity across it.
  EXPECT_LT(r.normalSpeed,
            0.02 * (beta * tauWall(r.thickness) +
                    rho * g * std::sin(10 * M_PI / 180) * r.thickness * r.thickness / (2 * mu)));
}

// tau0 = 50 Pa of the wall shear rho g H sin(theta) = 167 Pa: u_b = beta (tau_nt - tau0).
TEST(SlipWalls, FilmOnASlipWallWithAThresholdSlipsByTheExcessStress) {
  const FilmResult r =
      runFilm("slipTau0", "type slip; beta [-1 2 1 0 0 0 0] 5e-4; tau0 [1 -1 -2 0 0 0 0] 50;",
              [](double H) { return beta * (tauWall(H) - 50); });
  EXPECT_LT(r.profileError, 0.02);
  EXPECT_NEAR(r.slip / (beta * (tauWall(r.thickness) - 50)), 1.0, 0.02);
}

// tau0 = 300 Pa above the wall shear: the film sticks (u_b below the stick velocity,
// 1e-4 m/s by default) and has the noSlip profile.
TEST(SlipWalls, FilmOnASlipWallBelowItsThresholdSticks) {
  const FilmResult r =
      runFilm("stick", "type slip; beta 5e-4; tau0 300;", [](double) { return 0.0; });
  EXPECT_LT(r.profileError, 0.02);
  EXPECT_LT(std::abs(r.slip), 1e-4);
}

TEST(SlipWalls, FilmOnANoSlipWallHasTheParabolicProfile) {
  const FilmResult r = runFilm("noSlip", "type noSlip;", [](double) { return 0.0; });
  EXPECT_LT(r.profileError, 0.02);
  EXPECT_EQ(r.slip, 0.0);
}

// beta = 1e-12 m/(Pa s): a friction of 1e12 Pa s/m on the wall, the noSlip limit.
TEST(SlipWalls, FilmOnASlipWallTendsToNoSlipAsBetaVanishes) {
  const FilmResult r = runFilm("beta0", "type slip; beta 1e-12;", [](double) { return 0.0; });
  EXPECT_LT(r.profileError, 0.02);
  EXPECT_LT(std::abs(r.slip), 1e-6);
}

namespace {
// The mean velocity along the incline of a block 0.2 x 0.1 m sliding down a 20 degree wall
// (h = 0.005 m), against g sin(theta) t, at t = 0.1 ... 0.5 s.
void expectFrictionlessSlide(const std::string& tag, const std::string& condition) {
  const double theta = 20 * M_PI / 180;
  const Vector along(std::cos(theta), -std::sin(theta)), normal(std::sin(theta), std::cos(theta));
  auto at = [&](double s, double n) { return Vector(s * along + n * normal); };
  CaseRunner c("damBreak", tag);
  writeCase(c, at(-0.2, 0), at(3, 0), {at(0.3, 0), at(0.5, 0), at(0.5, 0.1), at(0.3, 0.1)}, 0.005,
            Vector(0, -g), condition, 0.5);
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  EXPECT_NE(solver.output.find("particles removed   0 "), std::string::npos) << solver.output;
  int checked = 0;
  for (const TimeFolder& folder : listTimeFolders(c.dir())) {
    if (folder.value == 0) continue;
    const CaseState s = readTimeFolder(folder.path);
    double sum = 0;
    int particles = 0;
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
      if (!s.nodes.isWall(i)) sum += s.nodes.u[i].dot(along), ++particles;
    const double expected = g * std::sin(theta) * folder.value;
    std::printf("%s: t = %g s, mean u.t %.5f m/s, g sin(theta) t %.5f\n", tag.c_str(), folder.value,
                sum / particles, expected);
    EXPECT_NEAR(sum / particles / expected, 1.0, 0.01) << "t = " << folder.name;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}
}  // namespace

TEST(SlipWalls, BlockOnAFrictionlessInclineAcceleratesAtGSinTheta) {
  expectFrictionlessSlide("freeSlip", "type freeSlip;");
}

TEST(SlipWalls, SlipTendsToFreeSlipAsBetaGrows) {
  expectFrictionlessSlide("betaLarge", "type slip; beta 1e12;");
}

// The damBreak tutorial on a frictionless (freeSlip) tank. The water accelerates along the
// bed, so the fixed wall nodes need the convective part of their inertia (the departure
// velocity along the wall): without it they ran ahead of the water above them (1.17 m/s
// under particles at 0.63 m/s at t = 0.06 s) and sheared the elements at the wall until
// they inverted (88 retried steps of 378). Measured with it: the wall nodes within 0.05 m/s of
// the particles above them (median 2.5%), 31 retries of 223 steps, the front within 1.6% of Martin
// & Moyce after the best delay (noSlip: 2.5%). The test asks for the tolerances of
// test_DamBreak.cpp for the front, 0.1 m/s (a tenth of the front's speed) for the wall
// nodes, and at most one step in five retried.
TEST(SlipWalls, DamBreakOnAFreeSlipBedCarriesTheWallNodesWithTheWater) {
  CaseRunner c("damBreak", "freeSlip");
  CaseRunner::write(c.dir() / "constant/wallConditions", "tank { type freeSlip; }\n");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  long steps = 0, retries = 0;
  const std::size_t end = solver.output.find("End of run");
  ASSERT_NE(end, std::string::npos);
  ASSERT_EQ(std::sscanf(solver.output.c_str() + solver.output.find("after", end),
                        "after %ld steps (%ld step retries)", &steps, &retries),
            2);
  EXPECT_LE(retries, steps / 5) << solver.output;
  const auto compare = c.run("compareFront", "-length 0.05715");
  ASSERT_EQ(compare.exitStatus, 0) << compare.output;
  double delay = -1, error = 1;
  const std::size_t at = compare.output.find("after delay dT = ");
  ASSERT_NE(at, std::string::npos) << compare.output;
  ASSERT_EQ(std::sscanf(compare.output.c_str() + at, "after delay dT = %lf: %lf%%", &delay, &error),
            2);
  EXPECT_LT(error / 100, 0.04) << compare.output;

  for (const char* time : {"0.06", "0.1"}) {
    const CaseState s = readTimeFolder(c.dir() / time);
    int checked = 0;
    for (std::size_t w = 0; w < s.nodes.size(); ++w) {
      // Wet bed nodes away from the corners.
      if (!s.nodes.isWall(w) || s.nodes.x[w].y() != 0.0 || s.nodes.u[w] == Vector::Zero() ||
          s.nodes.x[w].x() < 0.01)
        continue;
      double sum = 0;
      int near = 0;
      for (std::size_t i = 0; i < s.nodes.size(); ++i)
        if (!s.nodes.isWall(i) && std::abs(s.nodes.x[i].x() - s.nodes.x[w].x()) < s.nodes.h[w] &&
            s.nodes.x[i].y() < 2 * s.nodes.h[w])
          sum += s.nodes.u[i].x(), ++near;
      if (near == 0) continue;
      EXPECT_NEAR(s.nodes.u[w].x(), sum / near, 0.1)
          << "t = " << time << ", x = " << s.nodes.x[w].x();
      ++checked;
    }
    EXPECT_GT(checked, 10) << "t = " << time;
  }
}
