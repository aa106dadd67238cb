// Ground motion (constant/groundMotion, b = g - a(t) in the frame of the ground) against
// closed forms: a vertical acceleration changes the hydrostatic pressure to rho |g + a| depth
// exactly; a horizontal one tilts the still surface to the slope a/g; a harmonic record with
// no net velocity change leaves the first sloshing mode of linear theory (doc/theory.md,
// "Body force").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"
#include "support/DampedOscillation.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {
constexpr double g = 9.81, rho = 1000;

// The centroid's x of the water over time (the centreOfMass function `centre`).
void addCentroid(CaseRunner& c) {
  const std::string text = CaseRunner::read(c.dir() / "system/controlDict");
  const std::size_t at = text.find("functions\n{");
  ASSERT_NE(at, std::string::npos);
  CaseRunner::write(c.dir() / "system/controlDict",
                    text.substr(0, at + 11) +
                        "\n    centre { type centreOfMass; material water; }\n" +
                        text.substr(at + 11));
}

// First-mode angular frequency of a tank of length L and depth H (linear theory).
double sloshingOmega(double L, double H, int mode = 1) {
  const double k = mode * M_PI / L;
  return std::sqrt(g * k * std::tanh(k * H));
}
}  // namespace

// The ground accelerating upwards at 3 m/s^2 makes the water heavier: b = (0, -(g + 3)),
// and water at rest keeps the hydrostatic pressure rho (g + 3) (H - y) exactly (P1 holds a
// linear pressure, doc/theory.md, "Stabilization"), with no spurious velocity.
TEST(ShakenTank, VerticalAccelerationScalesTheHydrostaticPressure) {
  CaseRunner c("hydrostaticTank", "-groundUp");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
  c.setEntry("system/controlDict", "endTime", "0.3");
  CaseRunner::write(c.dir() / "constant/groundMotion",
                    "type table; values ((0 0 3) (1 0 3));  // for ever: clamped\n");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  const CaseState end = readTimeFolder(listTimeFolders(c.dir()).back().path);
  EXPECT_DOUBLE_EQ(end.time, 0.3);
  const double H = 0.1, b = g + 3;
  double pressureError = 0, speed = 0;
  for (std::size_t i = 0; i < end.nodes.size(); ++i) {
    if (end.nodes.isWall(i) && end.nodes.x[i].y() > H - 1e-9) continue;  // dry wall nodes
    pressureError =
        std::max(pressureError, std::abs(end.nodes.p[i] - rho * b * (H - end.nodes.x[i].y())));
    speed = std::max(speed, end.nodes.u[i].norm());
  }
  // Round-off: measured 6e-15 of rho |b| H and 1e-14 m/s.
  EXPECT_LT(pressureError, 1e-9 * rho * b * H);
  EXPECT_LT(speed, 1e-9);
}

// A tank accelerated horizontally at a = 0.2 g: the still surface tilts to the slope a/g
// against the acceleration, which moves the water's centroid by -(a/g) L^2 / (12 H) (the
// first moment of the wedge (L/2 - x) a/g over the area L H). The acceleration is ramped up
// over two periods of the first sloshing mode, which in linear theory leaves no sloshing
// (the response to a ramp of length T_r oscillates with 2 |sin(omega T_r / 2)| / (omega T_r)
// of the tilt: zero for T_r = 2 T); the mean of the centroid over the next two periods is
// the tilt. Tank L = H = 0.1 m, h = H/20 (400 particles), 2.2 s: about 2 s.
TEST(ShakenTank, HorizontalAccelerationTiltsTheStillSurface) {
  CaseRunner c("hydrostaticTank", "-groundSideways");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.005");
  c.setEntry("system/controlDict", "endTime", "2.2");
  c.setEntry("system/controlDict", "writeInterval", "0.05");
  addCentroid(c);
  const double L = 0.1, H = 0.1, a = 0.2 * g;
  const double period = 2 * M_PI / sloshingOmega(L, H), ramp = 2 * period;
  char text[128];
  std::snprintf(text, sizeof text, "type table; values ((0 0 0) (%.9g %.9g 0));\n", ramp, a);
  CaseRunner::write(c.dir() / "constant/groundMotion", text);
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  const auto rows = CaseRunner::table(c.dir() / "postProcessing/centre/0/centreOfMass.dat");
  const double tilt = -(a / g) * L * L / (12 * H);  // -1.667 mm
  double sum = 0, low = 1, high = -1;
  int count = 0;
  for (const auto& row : rows)
    if (row[0] >= ramp + 2 * period && row[0] <= ramp + 4 * period) {
      const double shift = row[1] - L / 2;
      sum += shift, ++count;
      low = std::min(low, shift), high = std::max(high, shift);
    }
  ASSERT_GT(count, 20);
  const double mean = sum / count, swing = 0.5 * (high - low);
  std::printf("centroid shift %.4f mm (theory %.4f mm), swing %.4f mm\n", 1e3 * mean, 1e3 * tilt,
              1e3 * swing);
  RecordProperty("shift", std::to_string(mean));
  // Measured -1.62 mm (2.5% short) with a swing of 0.20 mm. What is left: sloshing of the
  // higher modes, which the ramp does excite, the remeshing's jitter of the centroid (an
  // element of h^2 at L/2 moves it by 0.1 mm) and the spurious flow at the walls where the
  // tilted surface meets them (doc/theory.md, "Body force": the mesher's rules at walls know
  // the level of g, not of g - a).
  EXPECT_NEAR(mean, tilt, 0.08 * std::abs(tilt));
  EXPECT_LT(swing, 0.25 * std::abs(tilt));
}

// A harmonic record a = A sin(2 pi f t) for one whole cycle (no net velocity change: the
// ground ends at rest) shakes the sloshing tank (L = 0.4 m, H = 0.2 m, h = L/40) from rest.
// Linear theory, per mode n of the surface eta = sum eta_n cos(n pi x / L) (n odd):
//   eta_n'' + w_n^2 eta_n = (w_n^2 / g) (4 L / (n pi)^2) a(t),
// so after a record of duration d at angular frequency W (W d = 2 pi) the mode is left
// oscillating with the amplitude
//   R_n = K_n W / (w_n |w_n^2 - W^2|) 2 |sin(w_n d / 2)|,   K_n = (w_n^2 / g) 4 L A / (n pi)^2,
// and the centroid with 2 L R_n / ((n pi)^2 H). d = 1.5 periods of the first mode
// (|sin(w_1 d / 2)| = 1) and W = 2/3 w_1 leave mode 3 at 0.4% of mode 1 in the centroid.
// Linear theory is undamped: the discrete solution may not slosh more (by 5% for the
// amplitude's nonlinear corrections and the fit), and may slosh less by the decay the fit
// measures afterwards, applied over the record. Each is taken at the frequency the fit finds
// (1.3% above linear theory at L/40): the amplitude's sensitivity to it is 2.6 times its error.
// About 5 s.
TEST(ShakenTank, HarmonicRecordWithoutNetVelocityChangeLeavesBoundedSloshing) {
  CaseRunner c("sloshingTank", "-groundShaken");
  // Water at rest with a flat surface: the polygon of the tutorial's mode replaced by a box.
  {
    std::string text = CaseRunner::read(c.dir() / "system/blockPfemMeshDict");
    const std::size_t from = text.find("shape    polygon;"), to = text.find("U        (0 0);");
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    text.replace(from, to - from,
                 "shape box;\n        min (0 0);\n        max (0.4 0.2);\n        ");
    CaseRunner::write(c.dir() / "system/blockPfemMeshDict", text);
  }
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
  const double L = 0.4, H = 0.2, A = 0.4;
  const double w1 = sloshingOmega(L, H), d = 1.5 * 2 * M_PI / w1, f = 1 / d;
  const double end = d + 2.5 * 2 * M_PI / w1;
  c.setEntry("system/controlDict", "endTime", std::to_string(end));
  char text[160];
  std::snprintf(text, sizeof text,
                "type harmonic; amplitude (%g 0); frequency %.9g; start 0; duration %.9g;\n", A, f,
                d);
  CaseRunner::write(c.dir() / "constant/groundMotion", text);
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  const auto rows = CaseRunner::table(c.dir() / "postProcessing/centre/0/centreOfMass.dat");
  std::vector<double> t, x;
  for (const auto& row : rows)
    if (row[0] >= d) t.push_back(row[0] - d), x.push_back(row[1]);
  ASSERT_GT(t.size(), 100u);
  const auto fit = pfem::test::fitDampedOscillation(t, x, w1);
  const double W = 2 * M_PI * f;
  auto residual = [&](double w, int n) {
    const double shape = 4 * L / (n * n * M_PI * M_PI);
    const double K = w * w / g * shape * A;
    const double R = K * W / (w * std::abs(w * w - W * W)) * 2 * std::abs(std::sin(w * d / 2));
    return 2 * L * R / (n * n * M_PI * M_PI * H);  // in the centroid
  };
  const double theory = residual(fit.omega, 1);
  std::printf(
      "sloshing after the record: centroid amplitude %.3f mm, linear theory %.3f mm (at the "
      "fitted omega %.3f, theory %.3f), decay %.3f/s, mean %.4f mm from L/2\n",
      1e3 * fit.amplitude, 1e3 * theory, fit.omega, w1, fit.decay, 1e3 * (fit.mean - L / 2));
  RecordProperty("amplitude", std::to_string(fit.amplitude));
  // Measured 5.15 mm against 6.17 mm (0.84), decay 0.18/s: the lower bound is 0.77.
  EXPECT_LT(fit.amplitude, 1.05 * theory);
  EXPECT_GT(fit.amplitude, 0.95 * std::exp(-fit.decay * d) * theory);
  EXPECT_LT(fit.rmsResidual, 0.1 * fit.amplitude);
  // No net velocity change, no acceleration after it: the surface oscillates about level.
  EXPECT_NEAR(fit.mean, L / 2, 0.05 * fit.amplitude);
  EXPECT_LT(residual(sloshingOmega(L, H, 3), 3), 0.01 * residual(w1, 1));
}
