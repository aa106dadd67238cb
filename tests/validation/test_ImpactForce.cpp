// The force of water at rest on its walls (src/post/ImpactForce.hpp), from the solver's own
// time folders: on a vertical side 1/2 rho g H^2, on the bed rho g H L, on a 45 degree bank
// 1/2 rho g H^2 / sin 45 normal to it, each within 1%. The stress of the discrete solution is
// exact for water at rest (p linear, tau = 0), so the 1% is the margin for the waterline.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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
  return forceOnWall(state, std::vector<double>(state.triangles.size(), mu), [&](std::size_t s) {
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
