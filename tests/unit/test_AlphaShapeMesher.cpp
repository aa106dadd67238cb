// The alpha-shape mesher (src/mesh): Delaunay + circumradius test + boundary flags.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include "mesh/AlphaShapeMesher.hpp"

using namespace pfem;

namespace {

void addParticle(Nodes& nodes, const Vector& x, double h, int material = 0) {
  nodes.add(x, Vector::Zero(), h, std::int64_t(nodes.size()), material, -1, 0);
}

void addWallNode(Nodes& nodes, const Vector& x, double h) {
  nodes.add(x, Vector::Zero(), h, std::int64_t(nodes.size()), -1, 0, NodeFlag::wall);
}

// m x m particles at spacing h, from the origin.
Nodes squareLattice(int m, double h) {
  Nodes nodes;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) addParticle(nodes, {i * h, j * h}, h);
  return nodes;
}

double signedTriangleArea(const Nodes& nodes, const Triangle& t) {
  const Vector ab = nodes.x[t[1]] - nodes.x[t[0]], ac = nodes.x[t[2]] - nodes.x[t[0]];
  return 0.5 * (ab.x() * ac.y() - ab.y() * ac.x());
}

// Vertices of the convex hull (Andrew's monotone chain), collinear points excluded.
std::set<int> convexHull(const std::vector<Vector>& points) {
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return points[i].x() < points[j].x() ||
           (points[i].x() == points[j].x() && points[i].y() < points[j].y());
  });
  auto turn = [&](int o, int a, int b) {
    const Vector oa = points[a] - points[o], ob = points[b] - points[o];
    return oa.x() * ob.y() - oa.y() * ob.x();
  };
  std::vector<int> hull(2 * order.size());
  std::size_t k = 0;
  for (int i : order) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], i) <= 0) --k;
    hull[k++] = i;
  }
  for (std::size_t n = order.size() - 1, lower = k + 1; n-- > 0;) {
    const int i = order[n];
    while (k >= lower && turn(hull[k - 2], hull[k - 1], i) <= 0) --k;
    hull[k++] = i;
  }
  return std::set<int>(hull.begin(), hull.begin() + long(k) - 1);
}

}  // namespace

TEST(AlphaShapeMesher, SquareLatticeGivesTwoTrianglesPerCellAndTheFullArea) {
  const int m = 11;
  const double h = 0.1;
  Nodes nodes = squareLattice(m, h);
  std::vector<Triangle> triangles;
  const MeshingStatistics statistics = AlphaShapeMesher(1.3).mesh(nodes, triangles);

  // Each cell's triangles have circumradius h / sqrt(2) < 1.3 h: all kept.
  ASSERT_EQ(triangles.size(), std::size_t(2 * (m - 1) * (m - 1)));
  EXPECT_EQ(statistics.keptTriangles, triangles.size());
  EXPECT_EQ(statistics.delaunayTriangles, triangles.size());
  double area = 0.0;
  for (const Triangle& t : triangles) {
    const double a = signedTriangleArea(nodes, t);
    EXPECT_NEAR(a, 0.5 * h * h, 1e-15);  // counter-clockwise, half a cell
    area += a;
  }
  EXPECT_NEAR(area, (m - 1) * h * (m - 1) * h, 1e-12);

  // Free surface: exactly the nodes on the square's sides.
  std::size_t onSides = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int col = int(i) % m, row = int(i) / m;
    const bool side = col == 0 || row == 0 || col == m - 1 || row == m - 1;
    onSides += side;
    EXPECT_EQ(bool(nodes.flags[i] & NodeFlag::freeSurface), side) << "node " << i;
    EXPECT_FALSE(nodes.flags[i] & NodeFlag::isolated);
    EXPECT_FALSE(nodes.flags[i] & NodeFlag::interface);
  }
  EXPECT_EQ(statistics.freeSurfaceNodes, onSides);
  EXPECT_EQ(statistics.isolatedParticles, 0u);
}

TEST(AlphaShapeMesher, HugeAlphaKeepsTheWholeDelaunayTriangulation) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  Nodes nodes;
  const std::size_t n = 500;
  for (std::size_t i = 0; i < n; ++i)
    addParticle(nodes, {coordinate(random), coordinate(random)}, 0.05);
  std::vector<Triangle> triangles;
  const MeshingStatistics statistics = AlphaShapeMesher(1e9).mesh(nodes, triangles);

  // Euler: a triangulation of n points in general position with b of them on the hull
  // has 2n - 2 - b triangles.
  const std::set<int> hull = convexHull(nodes.x);
  EXPECT_EQ(triangles.size(), 2 * n - 2 - hull.size());
  EXPECT_EQ(statistics.delaunayTriangles, triangles.size());
  for (const Triangle& t : triangles) EXPECT_GT(signedTriangleArea(nodes, t), 0.0);
  // The mesh's boundary is the hull.
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(bool(nodes.flags[i] & NodeFlag::freeSurface), hull.count(int(i)) == 1) << i;
}

TEST(AlphaShapeMesher, AlphaTestUsesTheMeanSpacingOfTheThreeNodes) {
  // Equilateral triangle of side 1: circumradius 1/sqrt(3) = 0.577.
  auto meshed = [](double h0, double h1, double h2) {
    Nodes nodes;
    addParticle(nodes, {0, 0}, h0);
    addParticle(nodes, {1, 0}, h1);
    addParticle(nodes, {0.5, std::sqrt(0.75)}, h2);
    std::vector<Triangle> triangles;
    AlphaShapeMesher(1.3).mesh(nodes, triangles);
    return triangles.size();
  };
  EXPECT_EQ(meshed(0.5, 0.5, 0.5), 1u);  // 1.3 * 0.5 = 0.65 > 0.577
  EXPECT_EQ(meshed(0.4, 0.4, 0.4), 0u);  // 0.52 < 0.577
  EXPECT_EQ(meshed(0.4, 0.4, 0.7), 1u);  // mean 0.5
  EXPECT_EQ(meshed(0.2, 0.2, 0.9), 0u);  // mean 0.433: one large h does not decide
}

TEST(AlphaShapeMesher, TrianglesOfWallNodesOnlyAreDropped) {
  // Delaunay of A, B, C (wall) and P: C is inside ABP, so the faces are ABC, BPC, PAC.
  Nodes nodes;
  addWallNode(nodes, {0, 0}, 1.0);
  addWallNode(nodes, {1, 0}, 1.0);
  addWallNode(nodes, {0.5, 0.4}, 1.0);
  addParticle(nodes, {0.5, 2.0}, 1.0);
  std::vector<Triangle> triangles;
  const MeshingStatistics statistics = AlphaShapeMesher(1e9).mesh(nodes, triangles);
  EXPECT_EQ(statistics.delaunayTriangles, 3u);
  // ABC is never kept. BPC and PAC are wall-wall-particle triangles whose particle lies
  // beyond the inner wall node C (dropWallCornerTriangles): air above a wall, dropped too.
  EXPECT_TRUE(triangles.empty());
  EXPECT_TRUE(nodes.flags[3] & NodeFlag::isolated);
  for (const Triangle& t : triangles) {
    EXPECT_NE(std::find(t.begin(), t.end(), 3), t.end());  // each has the particle
    EXPECT_GT(signedTriangleArea(nodes, t), 0.0);
  }
  // Wall nodes carry the wall flag only.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(nodes.flags[i], NodeFlag::wall);

  // Walls alone make no mesh.
  Nodes walls;
  for (int i = 0; i < 10; ++i) addWallNode(walls, {std::cos(i * 0.6), std::sin(i * 0.6)}, 1.0);
  std::vector<Triangle> none;
  const MeshingStatistics wallOnly = AlphaShapeMesher(1e9).mesh(walls, none);
  EXPECT_GT(wallOnly.delaunayTriangles, 0u);
  EXPECT_TRUE(none.empty());
}

TEST(AlphaShapeMesher, ColumnOnAWallMeshesDownToTheWall) {
  // A 4 x 4 block of particles one spacing above a wall row: the gap to the wall is
  // meshed (wall nodes are mesh nodes), and the bottom particles are not free surface.
  const double h = 0.1;
  Nodes nodes;
  for (int i = -2; i <= 6; ++i) addWallNode(nodes, {i * h, 0}, h);
  for (int j = 1; j <= 4; ++j)
    for (int i = 0; i < 4; ++i) addParticle(nodes, {i * h, j * h}, h);
  std::vector<Triangle> triangles;
  AlphaShapeMesher(1.3).mesh(nodes, triangles);
  double area = 0.0;
  for (const Triangle& t : triangles) area += signedTriangleArea(nodes, t);
  // Exactly the 3 x 4 cells above the wall: the half cells at the feet of the sides
  // (wall (3h,0), (4h,0), particle (3h,h)) reach past the free surface along the wall and
  // are dropped (dropWallCornerTriangles).
  EXPECT_NEAR(area, 12 * h * h, 1e-12);
  for (std::size_t i = 9; i < 13; ++i) {  // the bottom row of particles
    const bool corner = i == 9 || i == 12;
    EXPECT_EQ(bool(nodes.flags[i] & NodeFlag::freeSurface), corner) << i;
  }
}

TEST(AlphaShapeMesher, IsolatedParticleIsDetected) {
  const double h = 0.1;
  Nodes nodes = squareLattice(5, h);
  addParticle(nodes, {2.0, 2.0}, h);  // 15 spacings from the block
  std::vector<Triangle> triangles;
  const MeshingStatistics statistics = AlphaShapeMesher(1.3).mesh(nodes, triangles);
  EXPECT_EQ(triangles.size(), 2u * 4u * 4u);
  EXPECT_EQ(statistics.isolatedParticles, 1u);
  EXPECT_TRUE(nodes.flags.back() & NodeFlag::isolated);
  EXPECT_FALSE(nodes.flags.back() & NodeFlag::freeSurface);
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
    EXPECT_FALSE(nodes.flags[i] & NodeFlag::isolated);
}

TEST(AlphaShapeMesher, InterfaceFlagsMarkParticlesNextToAnotherMaterial) {
  const double h = 0.1;
  const int m = 6;
  Nodes nodes;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) addParticle(nodes, {i * h, j * h}, h, i < 3 ? 0 : 1);
  std::vector<Triangle> triangles;
  AlphaShapeMesher(1.3).mesh(nodes, triangles);
  // Columns 2 and 3 touch across the material line; the diagonal of a cell can link
  // column 2 to column 3 only, so no other column is flagged.
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const int col = int(k) % m;
    EXPECT_EQ(bool(nodes.flags[k] & NodeFlag::interface), col == 2 || col == 3) << k;
  }
}

TEST(AlphaShapeMesher, FlagsAreRecomputedNotAccumulated) {
  const double h = 0.1;
  Nodes nodes = squareLattice(4, h);
  for (auto& f : nodes.flags) f = NodeFlag::freeSurface | NodeFlag::isolated | NodeFlag::interface;
  std::vector<Triangle> triangles;
  AlphaShapeMesher(1.3).mesh(nodes, triangles);
  const std::size_t interior = 1 * 4 + 1;  // (1,1)
  EXPECT_EQ(nodes.flags[interior], 0);
}

// A particle walled in by a fan of wall-wall-particle triangles (a particle left in a
// corner) has every edge in two triangles, so no free-surface flag of its own; its piece of
// the mesh would then have no p = 0 anywhere and a singular step system. It gets the flag
// (the pressure reference); a piece that has a free-surface particle is left as it is.
TEST(AlphaShapeMesher, AWalledInParticleIsThePressureReferenceOfItsPiece) {
  const double h = 0.1;
  Nodes nodes;
  addWallNode(nodes, {0, 0}, h);
  addWallNode(nodes, {h, 0}, h);
  addWallNode(nodes, {0, h}, h);
  addParticle(nodes, {0.3 * h, 0.3 * h}, h);  // node 3, inside the three wall nodes
  const std::vector<Triangle> fan{{0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  setBoundaryFlags(nodes, fan);
  EXPECT_TRUE(nodes.flags[3] & NodeFlag::freeSurface);

  // The same fan beside a lattice block sharing none of its nodes: the block keeps its
  // interior particles unflagged, the fan's particle is flagged.
  Nodes both = squareLattice(4, h);
  const int offset = int(both.size());
  for (int k = 0; k < 4; ++k)
    both.add(nodes.x[k] + Vector(1.0, 0), Vector::Zero(), h, std::int64_t(offset + k),
             k < 3 ? -1 : 0, k < 3 ? 0 : -1, k < 3 ? NodeFlag::wall : 0);
  std::vector<Triangle> triangles;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const int a = j * 4 + i;
      triangles.push_back({a, a + 1, a + 5});
      triangles.push_back({a, a + 5, a + 4});
    }
  for (const Triangle& t : fan) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  setBoundaryFlags(both, triangles);
  EXPECT_FALSE(both.flags[1 * 4 + 1] & NodeFlag::freeSurface);  // (1,1): interior
  EXPECT_TRUE(both.flags[0] & NodeFlag::freeSurface);           // the block's corner
  EXPECT_TRUE(both.flags[offset + 3] & NodeFlag::freeSurface);
}

TEST(SpatialOrder, IsAPermutationThatKeepsNeighboursClose) {
  const int m = 100;
  const double h = 0.01;
  std::vector<Vector> points;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) points.emplace_back(i * h, j * h);
  std::shuffle(points.begin(), points.end(), std::mt19937(3));
  const std::vector<int> order = spatialOrder(points);
  ASSERT_EQ(order.size(), points.size());
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], int(k));
  // Along a Hilbert curve consecutive lattice points are neighbours (h apart), but for
  // a side that is not a power of two the median cuts add a few longer jumps (mean
  // 1.2 h measured); in a random order two points are 0.52 of the side apart on average.
  double shuffled = 0.0, curve = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    shuffled += (points[k] - points[k - 1]).norm();
    curve += (points[order[k]] - points[order[k - 1]]).norm();
  }
  shuffled /= double(points.size() - 1);
  curve /= double(points.size() - 1);
  EXPECT_GT(shuffled, 0.3);
  EXPECT_LT(curve, 1.5 * h);
}

TEST(AlphaShapeMesher, WallCornerAboveTheSurfaceIsDroppedAndTheFluidKept) {
  // A unit square of fluid against a wall x = 0 (wall nodes w0 (0,0), w1 (0,1), w2 (0,2)),
  // particles p0 (1,0), p1 (1,1) on its free sides. The triangle (w1, p1, w2) is air above
  // the waterline: p1 is level with w1, which it also shares with the fluid below.
  Nodes nodes;
  addWallNode(nodes, {0, 0}, 1.0);  // 0
  addWallNode(nodes, {0, 1}, 1.0);  // 1
  addWallNode(nodes, {0, 2}, 1.0);  // 2
  addParticle(nodes, {1, 0}, 1.0);  // 3
  addParticle(nodes, {1, 1}, 1.0);  // 4
  std::vector<Triangle> triangles{{0, 3, 4}, {0, 4, 1}, {1, 4, 2}};
  setBoundaryFlags(nodes, triangles);
  EXPECT_EQ(dropWallCornerTriangles(nodes, triangles), 1u);
  ASSERT_EQ(triangles.size(), 2u);
  double area = 0;
  for (const Triangle& t : triangles) area += signedTriangleArea(nodes, t);
  EXPECT_NEAR(area, 1.0, 1e-15);
  EXPECT_TRUE(nodes.flags[4] & NodeFlag::freeSurface);
}

namespace {
// Each triangle as its sorted node indices, for comparing meshes in any order.
std::set<std::array<int, 3>> triangleSet(const std::vector<Triangle>& triangles) {
  std::set<std::array<int, 3>> set;
  for (Triangle t : triangles) {
    std::sort(t.begin(), t.end());
    set.insert(t);
  }
  return set;
}
}  // namespace

// Nodes added after a mesh() go into the kept Delaunay triangulation: the result is the
// mesh of all nodes, as mesh() makes it from scratch, with the same flags.
TEST(AlphaShapeMesher, AddedNodesGiveTheMeshOfAllNodes) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const double h = 0.1;
  Nodes nodes;
  for (int i = 0; i <= 10; ++i) addWallNode(nodes, {i * h, 0.0}, h);
  for (int j = 1; j <= 6; ++j)
    for (int i = 0; i <= 10; ++i)
      addParticle(nodes, {(i + jitter(random)) * h, (j + jitter(random)) * h}, h);
  AlphaShapeMesher incremental(1.3);
  std::vector<Triangle> triangles;
  incremental.mesh(nodes, triangles);
  const std::size_t first = nodes.size();
  for (int k = 0; k < 12; ++k)  // among the others, and one above the top row
    addParticle(nodes, {(0.5 + 0.8 * k) * h, (1.5 + (k % 6)) * h}, h);
  const MeshingStatistics added = incremental.addNodes(nodes, first, triangles);
  Nodes fresh = nodes;
  std::vector<Triangle> reference;
  const MeshingStatistics whole = AlphaShapeMesher(1.3).mesh(fresh, reference);
  EXPECT_EQ(triangleSet(triangles), triangleSet(reference));
  EXPECT_EQ(nodes.flags, fresh.flags);
  EXPECT_EQ(added.delaunayTriangles, whole.delaunayTriangles);
  EXPECT_EQ(added.freeSurfaceNodes, whole.freeSurfaceNodes);
  // Nodes that the last mesh did not hold are refused, not silently mis-meshed.
  EXPECT_THROW(incremental.addNodes(nodes, first, triangles), std::logic_error);
}

// Wall nodes along a 45 degree bank are collinear only to round-off, so the Delaunay
// triangulation holds flat wall-only faces along it; their circles are huge, every nearby
// particle is "on" them to a relative 1e-9, and flipping such ties (meant for lattice squares
// in a tank's corner) once wrecked the mesh along the bank. Every wall segment of the bank
// must be the base of a kept triangle, and no particle next to it a free-surface particle.
TEST(AlphaShapeMesher, MeshFollowsABankOffTheLattice) {
  const double h = 0.005;
  Nodes nodes;
  const int segments = 43;  // a bank of length 0.15 sqrt 2 in parts of 1.01 h
  const Vector toe(0.1, 0), top(0.25, 0.15);
  for (int k = 0; k <= segments; ++k)
    addWallNode(nodes, toe + (top - toe) * (double(k) / segments), h);
  // The lattice above the bank, at least h/2 from it, below y = 0.1 and left of x = 0.2.
  for (int j = 1; j <= 20; ++j)
    for (int i = 20; i <= 40; ++i) {
      const Vector p(i * h, j * h);
      if ((p.y() - (p.x() - 0.1)) / std::sqrt(2.0) >= 0.5 * h * (1 - 1e-9))
        addParticle(nodes, p, h);
    }
  std::vector<Triangle> triangles;
  AlphaShapeMesher(1.3).mesh(nodes, triangles);
  for (int k = 0; k < segments; ++k) {
    const Vector middle = 0.5 * (nodes.x[k] + nodes.x[k + 1]);
    if (middle.y() > 0.09 || middle.y() < 0.01) continue;  // the part under the lattice
    const bool based = std::any_of(triangles.begin(), triangles.end(), [&](const Triangle& t) {
      return std::count(t.begin(), t.end(), k) && std::count(t.begin(), t.end(), k + 1);
    });
    EXPECT_TRUE(based) << "wall segment " << k;
  }
  for (std::size_t i = segments + 1; i < nodes.size(); ++i) {
    const Vector& p = nodes.x[i];
    const bool besideTheBank = (p.y() - (p.x() - 0.1)) / std::sqrt(2.0) < 1.5 * h;
    if (besideTheBank && p.y() > 0.01 && p.y() < 0.09 && p.x() > 0.1 + 2 * h) {
      EXPECT_FALSE(nodes.flags[i] & NodeFlag::freeSurface) << p.transpose();
    }
  }
}

// Water at rest under a wall leaning over it: the alpha shape bridges the wedge of air
// between the surface y = 1 and the wall (nodes w0 at the waterline (1, 1), w1 (0.9, 1.6)).
// With gravity, the triangles on a level edge of the surface with a wall node above go,
// the water below stays; without gravity nothing is known to be level and nothing goes.
TEST(AlphaShapeMesher, AirUnderAnOverhangingWallIsDropped) {
  auto make = [](double leftHeight) {
    Nodes nodes;
    addWallNode(nodes, {1, 1}, 1.0);           // 0: w0, the waterline
    addWallNode(nodes, {0.9, 1.6}, 1.0);       // 1: w1, over the water
    addWallNode(nodes, {1.2, 0}, 1.0);         // 2: down the wall
    addParticle(nodes, {0.5, 1}, 1.0);         // 3: surface
    addParticle(nodes, {0, leftHeight}, 1.0);  // 4: surface
    addParticle(nodes, {0.4, 0.3}, 1.0);       // 5: below
    std::vector<Triangle> triangles{{4, 3, 1}, {3, 0, 1}, {5, 0, 3}, {5, 2, 0}, {4, 5, 3}};
    setBoundaryFlags(nodes, triangles);
    return std::make_pair(nodes, triangles);
  };
  auto [nodes, triangles] = make(1.0);
  EXPECT_EQ(dropAirAboveStillSurface(nodes, triangles, Vector(0, 1)), 2u);
  EXPECT_EQ(triangles.size(), 3u);
  for (const Triangle& t : triangles) EXPECT_EQ(std::count(t.begin(), t.end(), 1), 0);
  EXPECT_TRUE(nodes.flags[3] & NodeFlag::freeSurface);

  auto [still, same] = make(1.0);
  EXPECT_EQ(dropAirAboveStillSurface(still, same, Vector::Zero()), 0u);
  // A surface that is not level (the left particle 0.1 lower) is no still surface: the
  // triangle over it stays, and with it the one beside, whose particle it keeps inside.
  auto [sloped, slopedTriangles] = make(0.9);
  EXPECT_EQ(dropAirAboveStillSurface(sloped, slopedTriangles, Vector(0, 1)), 0u);
}

// The fluid's own corner at an acute waterline: on a bank at 30 degrees the last surface
// particle p is h from the waterline node w (level with it) but nearer, along the bank, to
// the node b below, which it shares with the water beneath. Measured along the bank it looks
// like air reaching past the surface; across gravity its free edge p-w is level: kept.
TEST(AlphaShapeMesher, CornerAtAnAcuteWaterlineIsKept) {
  auto make = [] {
    Nodes nodes;
    const Vector w(1, 1), b = w - Vector(std::cos(M_PI / 6), std::sin(M_PI / 6));
    addWallNode(nodes, b, 1.0);            // 0
    addWallNode(nodes, w, 1.0);            // 1
    addParticle(nodes, {0, 1}, 1.0);       // 2: p, on the surface
    addParticle(nodes, {-0.8, 0.4}, 1.0);  // 3: the water beneath
    std::vector<Triangle> triangles{{0, 1, 2}, {3, 0, 2}};
    setBoundaryFlags(nodes, triangles);
    return std::make_pair(nodes, triangles);
  };
  auto [withGravity, kept] = make();
  EXPECT_EQ(dropWallCornerTriangles(withGravity, kept, Vector(0, 1)), 0u);
  auto [without, dropped] = make();
  EXPECT_EQ(dropWallCornerTriangles(without, dropped), 1u);
}
