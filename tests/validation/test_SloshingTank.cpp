// First-mode sloshing (tutorials/sloshingTank): the period of the horizontal motion of the
// water's centroid against linear theory, omega^2 = g k tanh(k h), k = pi / L, within 3%.
// The centroid is a global signal; the surface elevation right at the (no-slip) wall is
// disturbed by the particles there and gives no clean zero crossings.
#include <gtest/gtest.h>

#include <cmath>

#include "support/CaseRunner.hpp"

using pfem::test::CaseRunner;

TEST(SloshingTank, PeriodMatchesLinearTheory) {
  CaseRunner c("sloshingTank");
  // h = L/40 instead of L/80 keeps the test quick (about 3 periods, 2.5 s).
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
  c.setEntry("system/controlDict", "max", "(0.015 1)");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  const auto rows = CaseRunner::table(c.dir() / "postProcessing/centre/0/centreOfMass.dat");
  ASSERT_GT(rows.size(), 50u);
  double mean = 0;
  for (const auto& r : rows) mean += r[1];
  mean /= rows.size();
  std::vector<double> crossings;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double s0 = rows[k - 1][1] - mean, s1 = rows[k][1] - mean;
    if (s0 * s1 < 0)
      crossings.push_back(rows[k - 1][0] - s0 * (rows[k][0] - rows[k - 1][0]) / (s1 - s0));
  }
  ASSERT_GE(crossings.size(), 5u) << "the water did not slosh";
  const double period = 2 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double g = 9.81, L = 0.4, depth = 0.2, k = M_PI / L;
  const double theory = 2 * M_PI / std::sqrt(g * k * std::tanh(k * depth));
  RecordProperty("period", std::to_string(period));
  EXPECT_NEAR(period, theory, 0.03 * theory) << "period " << period << " s, theory " << theory;
}
