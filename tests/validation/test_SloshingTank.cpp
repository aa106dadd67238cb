// First-mode sloshing (tutorials/sloshingTank): the period of the horizontal motion of the
// water's centroid against linear theory, omega^2 = g k tanh(k h), k = pi / L, within 3%.
// The centroid is a global signal; the surface elevation right at the (no-slip) wall is
// disturbed by the particles there and gives no clean zero crossings. The period comes from
// a least-squares fit of a damped oscillation to the whole record (support/
// DampedOscillation.hpp), which the small jumps of the centroid at remeshes do not upset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/CaseRunner.hpp"
#include "support/DampedOscillation.hpp"

using pfem::test::CaseRunner;

TEST(SloshingTank, PeriodMatchesLinearTheory) {
  CaseRunner c("sloshingTank");
  // The tutorial's h = L/80, to t = 2 s (2.7 periods) instead of 2.5 s: about 25 s. Coarser
  // lattices converge unevenly and leave the 3% too little room: under changes that should
  // not matter (nonlinear tolerance 3e-6 to 3e-5, Anderson depth 2, relaxationSteps 4) the
  // period moved between -1.5% and -3.1% at L/40 and between -1.8% and -2.2% at L/60; at
  // L/80 over the first 2 s it stayed between -0.54% and -0.62%.
  c.setEntry("system/controlDict", "endTime", "2");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  const auto rows = CaseRunner::table(c.dir() / "postProcessing/centre/0/centreOfMass.dat");
  ASSERT_GT(rows.size(), 50u);
  const std::vector<double> t = CaseRunner::column(rows, 0), x = CaseRunner::column(rows, 1);
  const double g = 9.81, L = 0.4, depth = 0.2, k = M_PI / L;
  const double omega = std::sqrt(g * k * std::tanh(k * depth));
  const auto fit = pfem::test::fitDampedOscillation(t, x, omega);
  // It sloshed, and the fit describes it: the fitted amplitude is the initial offset of the
  // centroid to within a factor 2, and the samples stay within a tenth of it (the remeshing
  // jitter is 2-5% of it).
  const double offset = std::abs(x.front() - fit.mean);
  ASSERT_GT(offset, 0.0);
  EXPECT_GT(fit.amplitude, 0.5 * offset) << "the water did not slosh";
  EXPECT_LT(fit.amplitude, 2.0 * offset);
  EXPECT_LT(fit.rmsResidual, 0.1 * fit.amplitude) << "not a damped oscillation";
  const double period = 2 * M_PI / fit.omega, theory = 2 * M_PI / omega;
  RecordProperty("period", std::to_string(period));
  EXPECT_NEAR(period, theory, 0.03 * theory) << "period " << period << " s, theory " << theory;

  // The wave gauge at the left wall (x = h/2, src/post/SurfaceElevation.hpp) sees the same
  // mode: its fitted period within 1% of the centroid's, and the fitted amplitude at t = 0
  // within 5% of the initial elevation there above the mean depth, A = 15 mm.
  const auto gauges = CaseRunner::table(c.dir() / "postProcessing/gauges/0/elevation.dat");
  ASSERT_GT(gauges.size(), 50u);
  const auto wall = pfem::test::fitDampedOscillation(CaseRunner::column(gauges, 0),
                                                     CaseRunner::column(gauges, 1), omega);
  const double wallPeriod = 2 * M_PI / wall.omega;
  RecordProperty("wallGaugePeriod", std::to_string(wallPeriod));
  std::printf("centroid period %.4f s, wall gauge period %.4f s, amplitude %.2f mm, mean %.4f m\n",
              period, wallPeriod, 1e3 * wall.amplitude, wall.mean);
  EXPECT_NEAR(wallPeriod, period, 0.01 * period) << "gauge " << wallPeriod << " s";
  EXPECT_NEAR(wall.amplitude, 0.015, 0.05 * 0.015) << "gauge amplitude " << wall.amplitude;
  EXPECT_NEAR(wall.mean, depth, 0.1 * 0.015);
}
