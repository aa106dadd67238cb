// The inclinedPlaneSlip tutorial (the paper's section 5.1): a granular mass
// (BinghamMohrCoulomb, c = 0, phi = 20 degrees) sliding down a 30 degree plane, run once with
// the plane noSlip and once with the slip law u_t = beta (tau_nt - tau0) (paper eq. 4), at
// h = H/10 (the tutorial runs H/15), to t = 0.5 s.
//
// * The slip law. The wall shear stress under the mass is taken from the mass's momentum
//   balance along the slope, tau_nt = M (g sin(theta) - dU/dt) / L_wet (M its mass, U its
//   mean velocity, L_wet the wetted length of the plane), which needs neither the slip law
//   nor the element stresses (the P1 stress of a wall triangle is the one at its centroid,
//   a first-order value at the wall, and scatters by +-20% from step to step in this mass).
//   The slip speed u_b is the mean tangential velocity of the wetted wall nodes, each
//   weighted by its half of the wetted segments (the share of the lumped friction it has in
//   the solver), so that the solver's friction on the plane is (u_b / beta + tau0) L_wet
//   while every wetted node slips; if that is the force the mass feels, u_b = beta (tau_nt -
//   tau0). What the comparison leaves besides is the central difference of U over the
//   writes, 0.025 s apart, the momentum exchanged at remeshes, and the wetted length, which
//   grows in steps of h as the mass spreads: its end segments, half under the mass, make a
//   single time's tau_nt uncertain by about h / L_wet = 1.3 to 2% at H/10. So the test asks for 2%
//   of the mean over the writes from t = 0.15 to 0.475 s (measured +0.05%) and 3% at each of them
//   (measured 2.3% at worst).
// * The slip run's mass moves faster (mean speed and travel of its centroid).
// * The trail: with noSlip the bed keeps material where the mass started; with slip the
//   whole mass leaves (README, "The trail").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {

constexpr double rho = 2000, gAlongSlope = 4.905, beta = 2e-3, tau0 = 100;
constexpr double spacing = 0.01, trailEnd = 0.05;  // the bed 0 <= x <= 0.05 m

struct Snapshot {
  double time = 0, area = 0, meanU = 0;  // U: the area-weighted mean velocity along the slope
  double wetted = 0, slipSpeed = 0;      // L_wet, the length-weighted mean wall-node speed
  double centre = 0, tail = 0;           // the mean and smallest x of the particles
  int onTrail = 0;                       // particles with x <= trailEnd
  double applied = NAN;  // bedForce's Ft (impactForce: the slip law's friction) [N/m]
};

Snapshot snapshot(const CaseState& s) {
  Snapshot r;
  r.time = s.time;
  const Nodes& n = s.nodes;
  double momentum = 0;
  std::vector<std::pair<int, int>> edges;
  for (const Triangle& t : s.triangles) {
    const Vector a = n.x[t[1]] - n.x[t[0]], b = n.x[t[2]] - n.x[t[0]];
    const double area = 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
    r.area += area;
    momentum += area * (n.u[t[0]].x() + n.u[t[1]].x() + n.u[t[2]].x()) / 3;
    for (int k = 0; k < 3; ++k)
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  }
  r.meanU = momentum / r.area;
  std::sort(edges.begin(), edges.end());
  double slip = 0;
  for (const Segment& w : s.wallSegments) {
    if (!std::binary_search(edges.begin(), edges.end(),
                            std::make_pair(std::min(w[0], w[1]), std::max(w[0], w[1]))))
      continue;
    const double length = (n.x[w[1]] - n.x[w[0]]).norm();
    r.wetted += length;
    slip += length / 2 * (n.u[w[0]].x() + n.u[w[1]].x());
  }
  r.slipSpeed = r.wetted > 0 ? slip / r.wetted : 0;
  int particles = 0;
  r.tail = 1e300;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n.isWall(i)) continue;
    r.centre += n.x[i].x();
    ++particles;
    r.tail = std::min(r.tail, n.x[i].x());
    if (n.x[i].x() <= trailEnd) ++r.onTrail;
  }
  r.centre /= std::max(particles, 1);
  return r;
}

// Every written time of the tutorial run at H/10 with the plane's condition `bed`.
std::vector<Snapshot> run(const std::string& tag, const std::string& bed) {
  CaseRunner c("inclinedPlaneSlip", tag);
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.01");
  CaseRunner::write(c.dir() / "constant/wallConditions", "bed { " + bed + " }\n");
  EXPECT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  EXPECT_EQ(solver.exitStatus, 0) << solver.output;
  const auto force = CaseRunner::table(c.dir() / "postProcessing/bedForce/0/force.dat");
  std::vector<Snapshot> snapshots;
  for (const TimeFolder& folder : listTimeFolders(c.dir())) {
    snapshots.push_back(snapshot(readTimeFolder(folder.path)));
    for (const auto& row : force)
      if (std::abs(row[0] - folder.value) < 1e-9) snapshots.back().applied = row[4];
  }
  return snapshots;
}

// Each run once per test process (ctest runs each test in its own): the slip law needs the
// slip run, the comparison both.
const std::vector<Snapshot>& slipRun() {
  static const std::vector<Snapshot> snapshots = run("-slip", "type slip; beta 2e-3; tau0 100;");
  return snapshots;
}
const std::vector<Snapshot>& noSlipRun() {
  static const std::vector<Snapshot> snapshots = run("-noSlip", "type noSlip;");
  return snapshots;
}

}  // namespace

TEST(InclinedPlaneSlip, SlipSpeedIsBetaTimesTheWallShearStressAboveTau0) {
  const std::vector<Snapshot>& slip = slipRun();
  ASSERT_GE(slip.size(), 20u);
  int checked = 0;
  double worst = 0, slipSum = 0, lawSum = 0, worstApplied = 0;
  for (std::size_t k = 1; k + 1 < slip.size(); ++k) {
    const Snapshot& s = slip[k];
    if (s.time < 0.15 - 1e-9) continue;  // the first 0.1 s: U(t) bends too fast for the writes
    const double dUdt =
        (slip[k + 1].meanU - slip[k - 1].meanU) / (slip[k + 1].time - slip[k - 1].time);
    const double tauNt = rho * s.area * (gAlongSlope - dUdt) / s.wetted;
    const double law = beta * (tauNt - tau0);
    const double error = (s.slipSpeed - law) / law;
    std::printf(
        "t %.3f: U %.4f m/s, dU/dt %+.3f m/s2, L_wet %.3f m, tau_nt %.1f Pa: u_b %.4f m/s, "
        "beta (tau_nt - tau0) %.4f m/s (%+.2f%%)\n",
        s.time, s.meanU, dUdt, s.wetted, tauNt, s.slipSpeed, law, 100 * error);
    worst = std::max(worst, std::abs(error));
    const double applied = s.applied / (tauNt * s.wetted) - 1;
    std::printf(
        "  the friction applied (bedForce): %.1f N/m, %+.2f%% of M (g sin(theta) - dU/dt)\n",
        s.applied, 100 * applied);
    worstApplied = std::max(worstApplied, std::isnan(applied) ? INFINITY : std::abs(applied));
    slipSum += s.slipSpeed;
    lawSum += law;
    ++checked;
  }
  std::printf(
      "mean over %d writes: u_b %.4f m/s, beta (tau_nt - tau0) %.4f m/s (%+.2f%%); worst "
      "single write %.2f%%\n",
      checked, slipSum / checked, lawSum / checked, 100 * (slipSum / lawSum - 1), 100 * worst);
  EXPECT_GE(checked, 12);
  EXPECT_NEAR(slipSum / lawSum, 1.0, 0.02);
  EXPECT_LT(worst, 0.03);
  // The same comparison as a force: bedForce's Ft, the friction the solver applied, is the
  // force that holds the mass back.
  EXPECT_LT(worstApplied, 0.03);
}

// The slip run's mass moves faster: its mean speed and the travel of its centroid.
//
// The trail, where the mass started, on its upstream eighth (0 <= x <= 0.05 m): the noSlip
// run leaves at least a row of particles there, trailEnd / h of them (its base is held by
// the plane while the mass shears over it); the slip run leaves none, its tail at least h
// beyond.
TEST(InclinedPlaneSlip, SlipRunMovesFasterAndLeavesNoTrailWhereNoSlipDoes) {
  const std::vector<Snapshot>&slip = slipRun(), &noSlip = noSlipRun();
  ASSERT_FALSE(slip.empty());
  ASSERT_FALSE(noSlip.empty());
  const Snapshot &s = slip.back(), &n = noSlip.back();
  std::printf(
      "t %.3g: mean speed slip %.4f, noSlip %.4f m/s; centroid travel slip %.4f, noSlip "
      "%.4f m\n",
      s.time, s.meanU, n.meanU, s.centre - slip.front().centre, n.centre - noSlip.front().centre);
  EXPECT_GT(s.meanU, n.meanU);
  EXPECT_GT(s.centre - slip.front().centre, n.centre - noSlip.front().centre);
  std::printf(
      "t %.3g: particles on 0 <= x <= %.3g m: noSlip %d, slip %d; tails at %.4f and "
      "%.4f m\n",
      s.time, trailEnd, n.onTrail, s.onTrail, n.tail, s.tail);
  EXPECT_GE(n.onTrail, int(std::lround(trailEnd / spacing)));
  EXPECT_EQ(s.onTrail, 0);
  EXPECT_GT(s.tail, trailEnd + spacing);
}
