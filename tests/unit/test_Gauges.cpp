// Wave gauges and run-up (src/post/SurfaceElevation.hpp, src/post/Runup.hpp) on meshes made
// by hand or by the mesher, against what the geometry gives.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mesh/AlphaShapeMesher.hpp"
#include "post/Runup.hpp"
#include "post/SurfaceElevation.hpp"

using namespace pfem;

namespace {

// A block of water particles (material 0) m wide and n high at spacing h, meshed.
CaseState block(int m, int n, double h) {
  CaseState s;
  s.nodes.materialNames = {"water", "sand"};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i)
      s.nodes.add({i * h, j * h}, Vector::Zero(), h, s.nodes.size(), 0, -1, 0);
  AlphaShapeMesher(1.3).mesh(s.nodes, s.triangles);
  return s;
}

}  // namespace

TEST(SurfaceElevation, FlatTopIsReadEverywhereAndDryGaugesAreMinusInfinity) {
  const double h = 0.1;
  const CaseState s = block(11, 5, h);  // x in [0, 1], top at y = 0.4
  const auto eta = surfaceElevation(s.nodes, s.triangles, 0, {0.0, 0.33, 0.5, 1.0, 1.2});
  for (int g = 0; g < 4; ++g) EXPECT_NEAR(eta[g], 0.4, 1e-12) << g;
  EXPECT_EQ(eta[4], -std::numeric_limits<double>::infinity());
  // Another material's gauge sees nothing of the water.
  EXPECT_EQ(surfaceElevation(s.nodes, s.triangles, 1, {0.5})[0],
            -std::numeric_limits<double>::infinity());
}

TEST(SurfaceElevation, SlopedTopIsInterpolatedAlongTheTriangles) {
  // One triangle with a sloping top edge from (0, 1) to (2, 2): at x = 0.5 the top is 1.25.
  CaseState s;
  s.nodes.materialNames = {"water"};
  for (const Vector& p : {Vector(0, 0), Vector(2, 2), Vector(0, 1)})
    s.nodes.add(p, Vector::Zero(), 1.0, s.nodes.size(), 0, -1, 0);
  s.triangles = {{0, 1, 2}};
  EXPECT_NEAR(surfaceElevation(s.nodes, s.triangles, 0, {0.5})[0], 1.25, 1e-15);
  EXPECT_NEAR(surfaceElevation(s.nodes, s.triangles, 0, {2.0})[0], 2.0, 1e-15);
}

TEST(Runup, HighestMeshedParticleInTheRegion) {
  const double h = 0.1;
  CaseState s = block(11, 5, h);
  // A drop above the block, alone: isolated after meshing.
  s.nodes.add({0.75, 2.0}, Vector::Zero(), h, s.nodes.size(), 0, -1, 0);
  AlphaShapeMesher(1.3).mesh(s.nodes, s.triangles);
  const Polygon right{{0.6, -1}, {2, -1}, {2, 3}, {0.6, 3}};
  EXPECT_NEAR(runupElevation(s.nodes, 0, right, false), 0.4, 1e-12);
  EXPECT_NEAR(runupElevation(s.nodes, 0, right, true), 2.0, 1e-12);
  // A triangle region that holds only the block's lower right corner: below the line from
  // (0.55, 0) to (1.05, 0.25), the highest particle is (1.0, 0.2).
  const Polygon corner{{0.55, -0.01}, {1.05, -0.01}, {1.05, 0.25}};
  EXPECT_NEAR(runupElevation(s.nodes, 0, corner, false), 0.2, 1e-12);
  EXPECT_EQ(runupElevation(s.nodes, 1, right, true), -std::numeric_limits<double>::infinity());
}
