// The binghamFilm tutorial against the analytic plug flow of a Bingham layer on an incline
// (doc/theory.md, "Materials"): with the yield stress tau_y = c and the layer's local depth
// h, the sheared zone is h_p = h - tau_y / (rho g sin theta) deep, u = (rho g sin theta / mu)
// (h_p y - y^2/2) in it and rho g sin theta h_p^2 / (2 mu) in the plug above. A layer thinner
// than the critical depth tau_y / (rho g sin theta) stays at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/FilmProfile.hpp"

using pfem::test::CaseRunner;

namespace {

constexpr double rho = 1000, gAlongSlope = 4.905, mu = 50, yield = 200, n = 100;

// The tutorial at `spacing` with a layer `depth` deep, run to `endTime`.
pfem::test::FilmProfile run(CaseRunner& c, const std::string& spacing, const std::string& depth,
                            const std::string& endTime) {
  c.setEntry("system/blockPfemMeshDict", "spacing", spacing);
  c.setEntry("system/blockPfemMeshDict", "layerDepth", depth);
  c.setEntry("system/controlDict", "endTime", endTime);
  return pfem::test::runFilm(c);
}

}  // namespace

// At h/10 (10 particles across the layer) the profile at the middle of the layer is within
// 3% of the plug speed of the analytic one at every sample point: the P1 field between the
// nodes misses a parabola of curvature rho g sin theta / mu by (h/10)^2/8 of it, 1.2% of the
// plug speed, and the regularization (n = 100 s) weakens the material where the shear rate
// falls below a few 1/n, at the yield surface. The tutorial's h/20 gives 1.6% at t = 0.3 s.
TEST(BinghamFilm, PlugFlowProfileInTheMiddleOfTheLayer) {
  CaseRunner c("binghamFilm", "-flow");
  const pfem::test::FilmProfile p = run(c, "0.01", "0.1", "0.3");
  ASSERT_EQ(p.u.size(), 20u);
  const double plugDepth = p.depth - yield / (rho * gAlongSlope);
  const double plugSpeed = rho * gAlongSlope * plugDepth * plugDepth / (2 * mu);
  int sampled = 0;
  const double worst = pfem::test::worstDifference(
      p, 0.1,
      [&](double y) {
        return y < plugDepth ? rho * gAlongSlope / mu * (plugDepth * y - y * y / 2) : plugSpeed;
      },
      plugSpeed, sampled);
  std::printf("t %.3g: depth %.5g m, plug %.4g m/s, worst error %.2f%% of it over %d points\n",
              p.time, p.depth, plugSpeed, 100 * worst, sampled);
  EXPECT_GE(sampled, 18);
  EXPECT_LT(worst, 0.03);
}

// A layer of 0.02 m, half the critical depth 0.0408 m, does not flow. The regularized law
// still creeps: at the bed the stress rho g sin theta h = 98 Pa is carried by a shear rate
// -ln(1 - tau / tau_y) / n = 6.7e-3 1/s, so no point of the layer moves faster than h times
// that, 1.35e-4 m/s; the flowing layer above runs at 0.17 m/s.
TEST(BinghamFilm, ALayerThinnerThanTheCriticalDepthStaysAtRest) {
  CaseRunner c("binghamFilm", "-rest");
  const pfem::test::FilmProfile p = run(c, "0.005", "0.02", "0.3");
  const double h = 0.02;
  const double bound = h * -std::log(1 - rho * gAlongSlope * h / yield) / n;
  double fastest = 0;
  for (double u : p.u)
    if (!std::isnan(u)) fastest = std::max(fastest, std::abs(u));
  std::printf("t %.3g: fastest sample %.3g m/s, creep bound %.3g m/s\n", p.time, fastest, bound);
  EXPECT_LT(fastest, bound);
  EXPECT_NEAR(p.depth, h, 0.05 * h);
}
