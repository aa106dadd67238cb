// Water at rest for 1 s (tutorials/hydrostaticTank): exact hydrostatic pressure, no
// spurious motion, no volume drift. Issue #3's tolerances: bed pressure error < 1% of
// rho g H, max |u| < 1e-3 sqrt(g H), volume drift < 0.1%.
#include <gtest/gtest.h>

#include <cmath>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

TEST(HydrostaticTank, PressureIsHydrostaticAndWaterStaysAtRest) {
  CaseRunner c("hydrostaticTank");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");  // H/10 keeps the test quick
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  const auto times = listTimeFolders(c.dir());
  ASSERT_GE(times.size(), 2u);
  EXPECT_DOUBLE_EQ(times.back().value, 1.0);
  const CaseState end = readTimeFolder(times.back().path);
  const double rho = 1000, g = 9.81, H = 0.1;
  double bedError = 0, maxSpeed = 0, maxPressureError = 0;
  for (std::size_t i = 0; i < end.nodes.size(); ++i) {
    const double y = end.nodes.x[i].y();
    if (end.nodes.isWall(i) && std::abs(y) < 1e-12 && end.nodes.x[i].x() > 1e-9 &&
        end.nodes.x[i].x() < 0.1 - 1e-9)
      bedError = std::max(bedError, std::abs(end.nodes.p[i] - rho * g * H));
    if (!end.nodes.isWall(i)) {
      maxSpeed = std::max(maxSpeed, end.nodes.u[i].norm());
      maxPressureError = std::max(maxPressureError, std::abs(end.nodes.p[i] - rho * g * (H - y)));
    }
  }
  EXPECT_LT(bedError, 0.01 * rho * g * H);
  EXPECT_LT(maxPressureError, 0.01 * rho * g * H);
  EXPECT_LT(maxSpeed, 1e-3 * std::sqrt(g * H));

  const auto volume = CaseRunner::table(c.dir() / "postProcessing/volume/0/volume.dat");
  ASSERT_FALSE(volume.empty());
  EXPECT_LT(CaseRunner::maxAbs(volume, 2), 1e-3);

  // The wave gauges (at the left wall, x = L/4 and L/2) read H within h/4 at every step.
  const auto gauges = CaseRunner::table(c.dir() / "postProcessing/gauges/0/elevation.dat");
  ASSERT_GT(gauges.size(), 50u);
  for (const auto& row : gauges)
    for (std::size_t k = 1; k < row.size(); ++k)
      EXPECT_NEAR(row[k], H, 0.25 * 0.01) << "gauge " << k << ", t = " << row[0];
}

// Without gravity water at rest stays at rest, with the volume correction on (issue 12,
// row 15): the correction's dilation of a drift of 1e-15 gave speeds of 1e-11 m/s, against
// which the nonlinear loop's update had to fall below round-off, and every step failed.
TEST(HydrostaticTank, WithoutGravityWaterAtRestStaysAtRest) {
  CaseRunner c("hydrostaticTank", "-noGravity");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
  c.setEntry("constant/g", "value", "(0 0)");
  c.setEntry("system/controlDict", "endTime", "0.2");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;
  EXPECT_NE(solver.output.find("(0 step retries)"), std::string::npos) << solver.output;
  const CaseState end = readTimeFolder(listTimeFolders(c.dir()).back().path);
  EXPECT_DOUBLE_EQ(end.time, 0.2);
  for (std::size_t i = 0; i < end.nodes.size(); ++i) {
    EXPECT_LT(end.nodes.u[i].norm(), 1e-9);
    EXPECT_LT(std::abs(end.nodes.p[i]), 1e-6);  // Pa: no gravity, no pressure
  }
}
