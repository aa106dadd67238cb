// The seismicTrigger tutorial at h/5 (5 particles across the layer): a layer of
// BinghamMohrCoulomb soil with an elastic phase (G) on a 20 degree slope, phi = 30 degrees,
// c = 300 Pa. Under gravity alone it settles elastically and stays; shaken by two cycles of
// a horizontal acceleration above its yield acceleration it slides, below it it does not
// (Newmark's sliding block, tutorials/seismicTrigger/README.md). The displacement is that of
// the surface at the middle of the layer: the velocity of the top point of the `profile`
// function object integrated over the steps (in the middle of a long layer the flow does
// not depend on x, so the point fixed in space sees the material's own motion).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "support/CaseRunner.hpp"

using pfem::test::CaseRunner;

namespace {

constexpr double rho = 2000, g = 9.81, depth = 0.1, G = 1e5;
const double theta = 20.0 * M_PI / 180.0, phi = 30.0 * M_PI / 180.0;
constexpr double cohesion = 300;

// The elastic settlement of the surface of an infinite layer: the shear stress
// rho g sin(theta) (h - y) over G, integrated across the layer.
const double settlement = rho * g * std::sin(theta) * depth * depth / (2 * G);
// The yield acceleration of the layer sliding on its base (README.md): a horizontal ground
// acceleration a uphill adds a cos(theta) along the slope and takes a sin(theta) from the
// normal.
const double yieldAcceleration =
    (cohesion / (rho * depth) + g * (std::cos(theta) * std::tan(phi) - std::sin(theta))) /
    (std::cos(theta) + std::sin(theta) * std::tan(phi));

struct SlopeRun {
  std::vector<double> time, displacement, fastest;  // per step; fastest over the 5 points
  std::string log;                                  // the solver's output
  double at(double t) const {  // the displacement at the last step at or before t
    std::size_t k = 0;
    while (k + 1 < time.size() && time[k + 1] <= t + 1e-9) ++k;
    return displacement.at(k);
  }
  double fastestIn(double from, double to) const {
    double v = 0;
    for (std::size_t k = 0; k < time.size(); ++k)
      if (time[k] >= from - 1e-9 && time[k] <= to + 1e-9) v = std::max(v, fastest[k]);
    return v;
  }
};

// Runs a copy of the tutorial at h/5 with the ground's uphill acceleration `amplitude`
// (m/s^2; 0: no constant/groundMotion) and `extraSolution` appended to pfemSolution.
SlopeRun run(const std::string& tag, double amplitude, const std::string& extraSolution = "") {
  CaseRunner c("seismicTrigger", tag);
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.02");
  if (amplitude == 0) {
    std::filesystem::remove(c.dir() / "constant/groundMotion");
  } else {
    char value[80];
    std::snprintf(value, sizeof value, "(%.6g %.6g)", -amplitude * std::cos(theta),
                  -amplitude * std::sin(theta));
    c.setEntry("constant/groundMotion", "amplitude", value);
  }
  if (!extraSolution.empty())
    CaseRunner::write(c.dir() / "system/pfemSolution",
                      CaseRunner::read(c.dir() / "system/pfemSolution") + "\n" + extraSolution);
  EXPECT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  EXPECT_EQ(solver.exitStatus, 0) << solver.output;
  SlopeRun r;
  r.log = solver.output;
  double x = 0, last = 0;
  for (const auto& row : CaseRunner::table(c.dir() / "postProcessing/profile/0/profile.dat")) {
    const double top = std::isnan(row.back()) ? 0.0 : row.back();
    x += top * (row[0] - last);
    last = row[0];
    double v = 0;
    for (std::size_t k = 1; k < row.size(); ++k)
      if (!std::isnan(row[k])) v = std::max(v, std::abs(row[k]));
    r.time.push_back(row[0]);
    r.displacement.push_back(x);
    r.fastest.push_back(v);
  }
  if (r.time.empty()) ADD_FAILURE() << "no profile written";
  EXPECT_NEAR(r.time.back(), 2.0, 1e-9);
  return r;
}

// The layer's fundamental shear mode has the period 4 h / sqrt(G / rho) = 0.057 s. At the
// steps of 0.01 s the run takes, backward Euler multiplies such an oscillation by
// 1 / sqrt(1 + (omega dt)^2) = 0.67 per step: the elastic settlement is over within a few
// periods and by t = 0.5 s nothing of it is left. What moves afterwards is creep: the bound
// allows 1% of the settling speed (the fastest point in the first 0.1 s), which would move
// the surface by the settlement itself in 1.5 s, and the displacement after 0.5 s must
// stay below a tenth of the settlement. The settlement is the infinite layer's within 30%
// (at h/5, with the layer's free lower end and its upper end on a wall: 0.39 mm for 0.34).
void expectAtRest(const SlopeRun& r, const char* what) {
  const double settled = r.at(0.5), end = r.at(2.0);
  const double early = r.fastestIn(0, 0.1), late = r.fastestIn(1.5, 2.0);
  std::printf(
      "%s: settlement %.4g mm at 0.5 s, %.4g mm at 2 s (infinite layer %.4g mm); "
      "fastest point %.3g m/s in the first 0.1 s, %.3g m/s in the last 0.5 s\n",
      what, 1e3 * settled, 1e3 * end, 1e3 * settlement, early, late);
  EXPECT_NEAR(settled, settlement, 0.3 * settlement);
  EXPECT_LT(std::abs(end - settled), 0.1 * settlement);
  EXPECT_LT(late, 0.01 * early);
  EXPECT_LT(r.fastestIn(0.5, 2.0), 0.01 * early);
}

}  // namespace

TEST(SeismicTrigger, ASlopeBelowItsFrictionAngleStaysAtItsElasticSettlement) {
  expectAtRest(run("-rest", 0), "at rest");
}

// The elastic history is per particle and the element's stress is the mean of its
// particles': a new triangulation at every step changes which particles each element
// averages, and the slope at rest must not notice (issue 9, item 3: the history carried
// through remeshing).
TEST(SeismicTrigger, RemeshedAtEveryStepTheSlopeKeepsItsSettlement) {
  expectAtRest(run("-remeshed", 0, "remeshing { alpha 1.3; remeshEveryStep yes; }"),
               "remeshed at every step");
}

// New particles take the mean of the fields of their edge's ends, the elastic stress
// included (core/Nodes.hpp, forEachField): with maxEdgeLength 1.3 every remesh splits the
// lattice's diagonals (1.41 h), 240 particles in all, each in the middle of the stressed
// slope. Had they come in with no stress, the elements around each would have lost a third
// of theirs and the slope would have settled again by a part of its settlement.
TEST(SeismicTrigger, ParticlesInsertedIntoTheSlopeCarryItsElasticStress) {
  const SlopeRun r =
      run("-inserted", 0, "remeshing { alpha 1.3; remeshEveryStep yes; maxEdgeLength 1.3; }");
  EXPECT_NE(r.log.find(", added "), std::string::npos) << r.log;
  EXPECT_EQ(r.log.find(", added 0,"), std::string::npos) << r.log;  // 240 at present
  expectAtRest(r, "with particles inserted at every remesh");
}

// The record of the tutorial, 0.5 g uphill and downhill at 2 Hz for two cycles, is 1.6
// times the yield acceleration (0.31 g): the layer slides in each of the two half cycles that
// throw it downhill and stops after them. Below the yield acceleration (0.2 g, 0.64 a_y) it
// moves elastically, by rho a cos(theta) h^2 / (2 G) = 0.18 mm, and, at h/5, slips a
// little more (1.2 mm beyond the settlement; where it yields is not located yet: the top
// row of elements, whose p is lowered by p = 0 on the free surface, is the likely place):
// the bound is a tenth of the slide above the yield acceleration, which Newmark's rigid
// block puts at zero.
TEST(SeismicTrigger, ShakingAboveTheYieldAccelerationSlidesAndBelowItDoesNot) {
  ASSERT_NEAR(yieldAcceleration / g, 0.311, 0.001);
  const SlopeRun rest = run("-still", 0);
  const SlopeRun above = run("-above", 0.5 * g);
  const SlopeRun below = run("-below", 0.2 * g);
  const double slide = above.at(2.0) - rest.at(2.0), slip = below.at(2.0) - rest.at(2.0);
  // The slide starts after the record first exceeds a_y (at t = 0.5 + asin(a_y / A) / (2 pi
  // f) = 0.553 s) and before the first half cycle ends (0.75 s).
  double onset = 0;
  for (std::size_t k = 0; k < above.time.size() && onset == 0; ++k)
    if (above.displacement[k] - rest.at(above.time[k]) > 1e-3) onset = above.time[k];
  std::printf(
      "slide %.4g mm above a_y (onset %.3g s), %.4g mm below it; elastic settlement "
      "%.4g mm\n",
      1e3 * slide, onset, 1e3 * slip, 1e3 * settlement);
  EXPECT_GT(slide, 0.02);
  EXPECT_GT(onset, 0.5 + std::asin(yieldAcceleration / (0.5 * g)) / (4 * M_PI));
  EXPECT_LT(onset, 0.75);
  EXPECT_LT(slip, 0.1 * slide);
  // After the record the slope is at rest again.
  EXPECT_LT(above.fastestIn(1.75, 2.0), 1e-3);
  EXPECT_LT(below.fastestIn(1.75, 2.0), 1e-3);
}
