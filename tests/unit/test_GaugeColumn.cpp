// Wave gauges with `surface column` (src/post/SurfaceElevation.hpp): the water standing on
// the bottom, without spray in the mesh above a gap of air, and through a layer of another
// material below it; where the line crosses the water once it reads what `highest` reads.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mesh/AlphaShapeMesher.hpp"
#include "post/SurfaceElevation.hpp"

using namespace pfem;

namespace {

// Rows j0..j1 (inclusive) of particles at spacing h, i = 0..m-1, of `material`.
void addRows(CaseState& s, int m, int j0, int j1, double h, int material) {
  for (int j = j0; j <= j1; ++j)
    for (int i = 0; i < m; ++i)
      s.nodes.add({i * h, j * h}, Vector::Zero(), h, s.nodes.size(), material, -1, 0);
}

CaseState meshed(CaseState s) {
  AlphaShapeMesher(1.3).mesh(s.nodes, s.triangles);
  return s;
}

}  // namespace

TEST(GaugeColumn, ReadsTheWaterOnTheBottomNotASheetOfSprayAboveIt) {
  const double h = 0.1;
  CaseState s;
  s.nodes.materialNames = {"water", "sand"};
  addRows(s, 11, 0, 4, h, 0);    // the water, top at y = 0.4
  addRows(s, 11, 10, 11, h, 0);  // a sheet of spray 0.5 above it, top at y = 1.1
  s = meshed(std::move(s));
  const auto column = surfaceElevation(s.nodes, s.triangles, 0, {0.5}, GaugeSurface::column);
  const auto highest = surfaceElevation(s.nodes, s.triangles, 0, {0.5}, GaugeSurface::highest);
  EXPECT_NEAR(column[0], 0.4, 1e-12);
  EXPECT_NEAR(highest[0], 1.1, 1e-12);
}

TEST(GaugeColumn, ReadsTheWaterThroughASlideDepositBelowIt) {
  const double h = 0.1;
  CaseState s;
  s.nodes.materialNames = {"water", "sand"};
  addRows(s, 11, 0, 2, h, 1);  // sand up to y = 0.2
  addRows(s, 11, 3, 6, h, 0);  // water on it, top at y = 0.6
  s = meshed(std::move(s));
  EXPECT_NEAR(surfaceElevation(s.nodes, s.triangles, 0, {0.55}, GaugeSurface::column)[0], 0.6,
              1e-12);
  // The sand's own gauge reads its top under the water: in the strip between the last row
  // of sand and the first of water, where the triangles of two sand particles end (which
  // diagonal the line crosses decides where).
  const double sand = surfaceElevation(s.nodes, s.triangles, 1, {0.55}, GaugeSurface::column)[0];
  EXPECT_GE(sand, 0.2 - 1e-12);
  EXPECT_LE(sand, 0.3 + 1e-12);
}

TEST(GaugeColumn, AgreesWithHighestWhereTheLineCrossesTheWaterOnce) {
  const double h = 0.1;
  CaseState s;
  s.nodes.materialNames = {"water"};
  addRows(s, 11, 0, 4, h, 0);
  s = meshed(std::move(s));
  const std::vector<double> gauges{0.0, 0.33, 0.5, 1.0, 1.2};
  const auto column = surfaceElevation(s.nodes, s.triangles, 0, gauges, GaugeSurface::column);
  const auto highest = surfaceElevation(s.nodes, s.triangles, 0, gauges, GaugeSurface::highest);
  for (std::size_t g = 0; g < gauges.size(); ++g) EXPECT_EQ(column[g], highest[g]) << g;
  EXPECT_EQ(column[4], -std::numeric_limits<double>::infinity());
}
