// The mohrCoulombFilm tutorial against the analytic profile of a cohesionless frictional
// layer on an incline (doc/theory.md, "Materials"): with tau_y = p tan(phi) and p = rho g
// cos(theta) (h - y), a layer on a plane steeper than its friction angle shears over its
// whole depth, u = rho g (sin theta - cos theta tan phi) / mu (h y - y^2/2), and one on a
// plane less steep stays at rest. This checks the pressure-dependent yield stress.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/FilmProfile.hpp"

using pfem::test::CaseRunner;

namespace {

constexpr double rho = 1000, g = 9.81, mu = 50, n = 100;
const double theta = 30 * std::numbers::pi / 180;

pfem::test::FilmProfile run(CaseRunner& c, const std::string& spacing, const std::string& phi) {
  c.setEntry("system/blockPfemMeshDict", "spacing", spacing);
  c.setEntry("constant/transportProperties", "phi", phi);
  return pfem::test::runFilm(c);
}

}  // namespace

// phi = 20 on 30 degrees, at h/10 (10 particles across the layer), t = 0.5 s (six decay
// times of the start-up): every sample within 2% of the analytic surface speed for the
// local depth. The P1 field between nodes misses the parabola by (h/10)^2/8 of its
// curvature, 1.25% of the surface speed; the regularization matters only in the top
// millimetre, where n |gdot| < 20.
TEST(MohrCoulombFilm, FlowsWithTheAnalyticProfileAboveItsFrictionAngle) {
  CaseRunner c("mohrCoulombFilm", "-flow");
  const pfem::test::FilmProfile p = run(c, "0.01", "20");
  ASSERT_EQ(p.u.size(), 20u);
  const double phi = 20 * std::numbers::pi / 180;
  const double drive = rho * g * (std::sin(theta) - std::cos(theta) * std::tan(phi)) / mu;
  const double surface = drive * p.depth * p.depth / 2;
  int sampled = 0;
  const double worst = pfem::test::worstDifference(
      p, 0.1, [&](double y) { return drive * (p.depth * y - y * y / 2); }, surface, sampled);
  std::printf("t %.3g: depth %.5g m, surface %.4g m/s, worst error %.2f%% of it over %d points\n",
              p.time, p.depth, surface, 100 * worst, sampled);
  EXPECT_GE(sampled, 18);
  EXPECT_LT(worst, 0.02);
}

// phi = 35 on 30 degrees: at rest. The regularized law creeps where the stress ratio
// tau / tau_y = tan(theta) / tan(phi) = 0.82 (the same at every depth) is carried by at
// most -ln(1 - 0.82) / n = 0.017 1/s, so the 0.1 m layer's surface creeps at h times that,
// 1.7e-3 m/s, a hundredth of the flowing layer's speed; the sampled speed may exceed it by
// the P1 error of a linear creep profile (none) and the start-up (the first steps), so at
// no time by more than 25%. The layer is held between end walls: a cohesionless material
// cannot keep the vertical faces of its ends, and their collapse, not the slope, would set
// the middle moving.
TEST(MohrCoulombFilm, StaysAtRestBelowItsFrictionAngle) {
  CaseRunner c("mohrCoulombFilm", "-rest");
  c.setEntry("system/blockPfemMeshDict", "points", "((0 0.15) (0 0) (2 0) (2 0.15))");
  const pfem::test::FilmProfile p = run(c, "0.01", "35");
  const double ratio = std::tan(theta) / std::tan(35 * std::numbers::pi / 180);
  const double bound = 0.1 * -std::log(1 - ratio) / n;
  double fastest = 0;
  for (const auto& row : CaseRunner::table(c.dir() / "postProcessing/profile/0/profile.dat"))
    for (std::size_t k = 1; k < row.size(); ++k)
      if (!std::isnan(row[k])) fastest = std::max(fastest, std::abs(row[k]));
  std::printf("up to t %.3g: fastest sample %.3g m/s, creep bound %.3g m/s\n", p.time, fastest,
              bound);
  EXPECT_LT(fastest, 1.25 * bound);
  EXPECT_NEAR(p.depth, 0.1, 0.02 * 0.1);
}
