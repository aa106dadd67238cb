// Plane geometry, wall discretization and lattice filling (src/geometry).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/Body.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/Scene.hpp"
#include "geometry/Wall.hpp"
#include "io/Dictionary.hpp"

using namespace pfem;

namespace {

// The damBreak column: a = 2.25 in, h = a/16, in a tank 8a long and 3a high.
const double a = 0.05715;
const double h = a / 16.0;

Wall makeWall(std::vector<Vector> points, double spacing, bool closed = false) {
  Wall wall;
  wall.name = "wall";
  wall.points = std::move(points);
  wall.spacing = spacing;
  wall.closed = closed;
  return wall;
}

Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// An L: the unit square without its upper-right quarter (area 3/4).
const Polygon lShape{{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}};

double minimumDistanceToSegments(const Vector& p, const std::vector<LineSegment>& segments) {
  double d = 1e300;
  for (const auto& s : segments) d = std::min(d, distancePointSegment(p, s[0], s[1]));
  return d;
}

}  // namespace

TEST(Polygon, AreaIsSignedByOrientation) {
  EXPECT_DOUBLE_EQ(signedArea(lShape), 0.75);
  Polygon reversed(lShape.rbegin(), lShape.rend());
  EXPECT_DOUBLE_EQ(signedArea(reversed), -0.75);
  EXPECT_DOUBLE_EQ(polygonArea(reversed), 0.75);
}

TEST(Polygon, DistancePointSegment) {
  const Vector p0(0, 0), p1(2, 0);
  EXPECT_DOUBLE_EQ(distancePointSegment({1, 3}, p0, p1), 3.0);             // foot inside
  EXPECT_DOUBLE_EQ(distancePointSegment({5, 4}, p0, p1), 5.0);             // beyond the end: 3-4-5
  EXPECT_DOUBLE_EQ(distancePointSegment({-1, 0}, p0, p1), 1.0);            // on the line, before it
  EXPECT_DOUBLE_EQ(distancePointSegment({1, 1}, p0, p0), std::sqrt(2.0));  // degenerate
}

TEST(Polygon, SegmentIntersection) {
  EXPECT_TRUE(segmentsIntersect({0, 0}, {1, 1}, {0, 1}, {1, 0}));       // crossing
  EXPECT_TRUE(segmentsIntersect({0, 0}, {1, 0}, {1, 0}, {1, 1}));       // shared end
  EXPECT_TRUE(segmentsIntersect({0, 0}, {1, 0}, {0.5, 0}, {0.5, 1}));   // T junction
  EXPECT_TRUE(segmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));       // collinear overlap
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));      // collinear apart
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));      // parallel
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 1}, {2, 0}, {1.6, 0.6}));  // would meet if longer
}

TEST(Polygon, PointLocationInANonConvexPolygon) {
  const double tolerance = 1e-12;
  EXPECT_EQ(locatePoint({0.25, 0.25}, lShape, tolerance), PointLocation::inside);
  EXPECT_EQ(locatePoint({0.25, 0.75}, lShape, tolerance), PointLocation::inside);
  EXPECT_EQ(locatePoint({0.75, 0.75}, lShape, tolerance), PointLocation::outside);  // the notch
  EXPECT_EQ(locatePoint({1.5, 0.25}, lShape, tolerance), PointLocation::outside);
  EXPECT_EQ(locatePoint({0.75, 0.5}, lShape, tolerance), PointLocation::boundary);
  EXPECT_EQ(locatePoint({0, 0}, lShape, tolerance), PointLocation::boundary);  // a corner
  // The answer does not depend on the orientation of the vertex list.
  const Polygon reversed(lShape.rbegin(), lShape.rend());
  EXPECT_EQ(locatePoint({0.25, 0.75}, reversed, tolerance), PointLocation::inside);
  EXPECT_EQ(locatePoint({0.75, 0.75}, reversed, tolerance), PointLocation::outside);
  // Within the tolerance of an edge counts as on it.
  EXPECT_EQ(locatePoint({0.5, 1e-9}, lShape, 1e-8), PointLocation::boundary);
  EXPECT_EQ(locatePoint({0.5, 1e-9}, lShape, 1e-10), PointLocation::inside);
}

TEST(Polygon, SelfIntersection) {
  EXPECT_FALSE(findSelfIntersection(lShape));
  EXPECT_FALSE(findSelfIntersection({{0, 0}, {1, 0}, {0, 1}}));
  // A bow tie: edges 0 and 2 cross.
  const auto bowTie = findSelfIntersection({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  ASSERT_TRUE(bowTie);
  EXPECT_EQ(*bowTie, std::make_pair(0, 2));
  // An edge that folds back along its neighbour.
  const auto fold = findSelfIntersection({{0, 0}, {1, 0}, {0.5, 0}, {0.5, 1}});
  ASSERT_TRUE(fold);
  EXPECT_EQ(*fold, std::make_pair(0, 1));
  // A vertex touching a non-neighbouring edge.
  EXPECT_TRUE(findSelfIntersection({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}));
  // A repeated point is a zero-length edge, reported as (i, i).
  const auto repeated = findSelfIntersection({{0, 0}, {1, 0}, {1, 0}, {0, 1}});
  ASSERT_TRUE(repeated);
  EXPECT_EQ(*repeated, std::make_pair(1, 1));
}

TEST(Polygon, TriangulationCoversTheArea) {
  // A star with 7 points (strongly non-convex), both orientations, and the L.
  Polygon star;
  for (int k = 0; k < 14; ++k) {
    const double radius = k % 2 ? 0.4 : 1.0, angle = 2 * M_PI * k / 14;
    star.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  for (const Polygon& polygon : {lShape, star, Polygon(star.rbegin(), star.rend())}) {
    const auto triangles = triangulatePolygon(polygon);
    EXPECT_EQ(triangles.size(), polygon.size() - 2);
    double sum = 0.0;
    for (const auto& t : triangles) {
      const double twiceArea = cross(t[1] - t[0], t[2] - t[0]);
      EXPECT_GT(twiceArea, 0.0);  // counter-clockwise
      sum += 0.5 * twiceArea;
      // Each triangle lies inside the polygon: its centroid does.
      EXPECT_EQ(locatePoint((t[0] + t[1] + t[2]) / 3.0, polygon, 1e-12), PointLocation::inside);
    }
    EXPECT_NEAR(sum, polygonArea(polygon), 1e-12);
  }
}

TEST(Polygon, InteriorOverlap) {
  const double tolerance = 1e-9;
  const Polygon unit = box(0, 0, 1, 1);
  EXPECT_FALSE(interiorsOverlap(unit, box(1, 0, 2, 1), tolerance));  // side by side
  EXPECT_FALSE(interiorsOverlap(unit, box(1, 1, 2, 2), tolerance));  // corner to corner
  EXPECT_FALSE(interiorsOverlap(unit, box(3, 3, 4, 4), tolerance));  // far apart
  EXPECT_TRUE(interiorsOverlap(unit, box(0.9, 0, 2, 1), tolerance));
  EXPECT_TRUE(interiorsOverlap(unit, box(0.2, 0.2, 0.4, 0.4), tolerance));  // contained
  EXPECT_TRUE(interiorsOverlap(unit, unit, tolerance));                     // identical
  // A box in the notch of the L touches it along two sides but shares no area.
  EXPECT_FALSE(interiorsOverlap(lShape, box(0.5, 0.5, 1, 1), tolerance));
  EXPECT_TRUE(interiorsOverlap(lShape, box(0.4, 0.4, 1, 1), tolerance));
  // Penetration below the tolerance counts as touching.
  EXPECT_FALSE(interiorsOverlap(unit, box(1 - 1e-12, 0, 2, 1), tolerance));
}

TEST(Polygon, SegmentThroughInterior) {
  const double tolerance = 1e-9;
  const Polygon unit = box(0, 0, 1, 1);
  EXPECT_FALSE(segmentCrossesInterior({-1, 0}, {2, 0}, unit, tolerance));        // along the bottom
  EXPECT_FALSE(segmentCrossesInterior({0, -1}, {0, 2}, unit, tolerance));        // along a side
  EXPECT_FALSE(segmentCrossesInterior({1, 1}, {2, 3}, unit, tolerance));         // touches a corner
  EXPECT_FALSE(segmentCrossesInterior({2, 0}, {2, 1}, unit, tolerance));         // outside
  EXPECT_TRUE(segmentCrossesInterior({-1, 0.5}, {2, 0.5}, unit, tolerance));     // right through
  EXPECT_TRUE(segmentCrossesInterior({0.5, 0.5}, {2, 0.5}, unit, tolerance));    // starts inside
  EXPECT_TRUE(segmentCrossesInterior({0.2, 0.2}, {0.4, 0.3}, unit, tolerance));  // all inside
  // Along a diagonal: the interior, although the segment touches only corners.
  EXPECT_TRUE(segmentCrossesInterior({0, 0}, {1, 1}, unit, tolerance));
  // Across the notch of the L, from one of its reflex sides to the other: outside.
  EXPECT_FALSE(segmentCrossesInterior({0.5, 1}, {1, 0.5}, lShape, tolerance));
  EXPECT_TRUE(segmentCrossesInterior({0.25, 1}, {1, 0.25}, lShape, tolerance));
}

TEST(Wall, DiscretizationCountsAndSpacing) {
  // The damBreak tank: left (3a), bottom (8a), right (3a); lengths are multiples of h
  // only up to rounding, which must not add a part.
  const Wall tank = makeWall({{0, 3 * a}, {0, 0}, {8 * a, 0}, {8 * a, 3 * a}}, h);
  const WallDiscretization d = discretizeWall(tank);
  ASSERT_EQ(d.nodes.size(), std::size_t(48 + 128 + 48 + 1));
  ASSERT_EQ(d.segments.size(), d.nodes.size() - 1);
  for (const auto& s : d.segments) EXPECT_NEAR((d.nodes[s[1]] - d.nodes[s[0]]).norm(), h, 1e-12);
  // Corners are nodes.
  EXPECT_EQ(d.nodes[0], Vector(0, 3 * a));
  EXPECT_EQ(d.nodes[48], Vector(0, 0));
  EXPECT_EQ(d.nodes[48 + 128], Vector(8 * a, 0));
  EXPECT_EQ(d.nodes.back(), Vector(8 * a, 3 * a));
}

TEST(Wall, PartsAreEqualAndNoLongerThanTheSpacing) {
  // 0.13 / 0.05 = 2.6: three equal parts of 0.04333.
  const WallDiscretization d = discretizeWall(makeWall({{0, 0}, {0.13, 0}}, 0.05));
  ASSERT_EQ(d.nodes.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(d.nodes[k].x(), 0.13 * k / 3.0, 1e-15);
}

TEST(Wall, ClosedPolylineDoesNotRepeatItsStart) {
  const WallDiscretization d = discretizeWall(makeWall(box(0, 0, 1, 1), 0.25, true));
  ASSERT_EQ(d.nodes.size(), 16u);
  ASSERT_EQ(d.segments.size(), 16u);
  EXPECT_EQ(d.segments.back()[1], 0);  // closes on the first node
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    for (std::size_t j = i + 1; j < d.nodes.size(); ++j)
      EXPECT_GT((d.nodes[i] - d.nodes[j]).norm(), 0.2);
}

TEST(BodyFill, BoxInAWallCornerGetsExactlyWidthTimesHeightOverHSquared) {
  const std::vector<LineSegment> walls{{Vector(0, 3 * a), Vector(0, 0)},
                                       {Vector(0, 0), Vector(8 * a, 0)}};
  const auto particles = fillBody(box(0, 0, a, 2 * a), h, walls, {});
  EXPECT_EQ(particles.size(), std::size_t(16 * 32));
  for (const Vector& p : particles) {
    EXPECT_GE(minimumDistanceToSegments(p, walls), h * (1 - 1e-9));  // first row at h
    EXPECT_LE(p.x(), a * (1 + 1e-12));
    EXPECT_LE(p.y(), 2 * a * (1 + 1e-12));
  }
  // The free sides carry particles (so the mesh covers the box, not a shrunk box).
  int onRight = 0, onTop = 0;
  for (const Vector& p : particles) {
    onRight += std::abs(p.x() - a) < 1e-12;
    onTop += std::abs(p.y() - 2 * a) < 1e-12;
  }
  EXPECT_EQ(onRight, 32);
  EXPECT_EQ(onTop, 16);
}

TEST(BodyFill, FreeBoxIncludesItsWholeBoundary) {
  EXPECT_EQ(fillBody(box(0, 0, 1, 1), 0.25, {}, {}).size(), 25u);
  // Width 1.1 is not a multiple of 0.25: the right side x = 1.1 gets its own particles,
  // the lattice column x = 1.0 (0.1 from it) goes, and the bottom and top sides are split
  // into 5 parts of 0.22: 18 on the boundary, 3 x 3 inside.
  const auto wide = fillBody(box(0, 0, 1.1, 1), 0.25, {}, {});
  EXPECT_EQ(wide.size(), 27u);
  int onRight = 0;
  for (const Vector& p : wide) onRight += std::abs(p.x() - 1.1) < 1e-12;
  EXPECT_EQ(onRight, 5);
  // A wall through the middle keeps particles h/2 away: the row on it goes, no other.
  const std::vector<LineSegment> wall{{Vector(-1, 0.5), Vector(2, 0.5)}};
  EXPECT_EQ(fillBody(box(0, 0, 1, 1), 0.25, wall, {}).size(), 20u);
}

TEST(BodyFill, PolygonGetsItsBoundaryLayerAndTheLatticeInside) {
  // Right triangle with legs 1, h = 0.25: 4 + 4 particles on the legs, 6 on the
  // hypotenuse (length sqrt 2, 6 parts, its ends included once), and the lattice points
  // at least h/2 inside: (0.25 0.25) (0.5 0.25) (0.25 0.5).
  const auto triangle = fillBody({{0, 0}, {1, 0}, {0, 1}}, 0.25, {}, {});
  EXPECT_EQ(triangle.size(), 17u);
  for (const Vector& p : triangle) {
    EXPECT_TRUE(locatePoint(p, {{0, 0}, {1, 0}, {0, 1}}, 1e-12) != PointLocation::outside);
    for (const Vector& q : triangle) {
      if (&p != &q) {
        EXPECT_GT((p - q).norm(), 0.17);
      }
    }
  }
  // The L, h = 0.25, sides on the lattice: 16 particles on its boundary and 5 inside, the
  // 21 lattice points of the unit square outside the notch.
  EXPECT_EQ(fillBody(lShape, 0.25, {}, {}).size(), 21u);
}

TEST(BodyFill, SideOnASlopingWallIsLeftToTheWallNodes) {
  // Water below y = 0.1 against a 30 degree slope from (0.1, 0): the sloping side is the
  // wall's; no particle is nearer than h/4 to it, the lattice none nearer than h/2, and the
  // free top is a row of particles at y = 0.1 up to h from the waterline.
  const double spacing = 0.005;
  const double run = 0.1 / std::tan(M_PI / 6);
  const Vector toe(0.1, 0), waterline(0.1 + run, 0.1);
  const std::vector<LineSegment> walls{
      {Vector(0, 0.15), Vector(0, 0)}, {Vector(0, 0), toe}, {toe, Vector(0.1 + 1.5 * run, 0.15)}};
  const Polygon water{{0, 0}, toe, waterline, {0, 0.1}};
  const auto particles = fillBody(water, spacing, walls, {});
  int topRow = 0;
  double lastOnTop = 0;
  for (const Vector& p : particles) {
    const double toSlope = distancePointSegment(p, walls[2][0], walls[2][1]);
    EXPECT_GE(toSlope, 0.25 * spacing);
    if (std::abs(p.y() - 0.1) < 1e-12) {
      ++topRow;
      lastOnTop = std::max(lastOnTop, p.x());
    } else {
      EXPECT_GE(minimumDistanceToSegments(p, walls), 0.5 * spacing * (1 - 1e-9));
    }
  }
  // The top side from (0, 0.1) to the waterline: ceil(length / h) parts, the wall's ends
  // (the left wall and the waterline) not particles.
  const int parts = int(std::ceil((0.1 + run) / spacing));
  EXPECT_EQ(topRow, parts - 1);
  EXPECT_NEAR(waterline.x() - lastOnTop, (0.1 + run) / parts, 1e-12);
}

TEST(Wall, BodyVerticesOnAWallBecomeNodes) {
  // A slope of length 1 at h = 0.3 has 4 parts; a waterline at 0.5 of it is none of their
  // nodes, so the slope is cut there and each half split into 2 parts of 0.25.
  const Vector top(std::cos(0.5), std::sin(0.5));
  const Wall slope = makeWall({{0, 0}, top}, 0.3);
  const WallDiscretization d = discretizeWall(slope, {0.5 * top, Vector(5, 5)});
  ASSERT_EQ(d.nodes.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR((d.nodes[k] - 0.25 * k * top).norm(), 0.0, 1e-15);
  EXPECT_EQ(d.nodes[2], 0.5 * top);  // the point itself, not a rounded copy
  // A point at 0.6: pieces of 0.6 (2 parts of 0.3) and 0.4 (2 parts of 0.2).
  const WallDiscretization e = discretizeWall(slope, {0.6 * top});
  ASSERT_EQ(e.nodes.size(), 5u);
  EXPECT_NEAR((e.nodes[1] - 0.3 * top).norm(), 0.0, 1e-15);
  EXPECT_NEAR((e.nodes[3] - 0.8 * top).norm(), 0.0, 1e-15);
  // A point on a regular node changes nothing (the lattice cases stay bit-identical).
  const WallDiscretization regular = discretizeWall(slope);
  const WallDiscretization same = discretizeWall(slope, {0.75 * top});
  EXPECT_EQ(regular.nodes, same.nodes);
}

TEST(Scene, PlaceNodesNumbersWallsFirstAndSharesCorners) {
  Scene scene;
  Wall left = makeWall({{0, 1}, {0, 0}}, 0.25);
  left.name = "left";
  Wall bottom = makeWall({{0, 0}, {2, 0}}, 0.25);
  bottom.name = "bottom";
  scene.walls = {left, bottom};
  Body column;
  column.name = "column";
  column.material = "water";
  column.materialIndex = 1;
  column.boundary = box(0, 0, 0.5, 1);
  column.spacing = 0.25;
  column.velocity = Vector(0.5, 0);
  scene.bodies = {column};

  CaseState state;
  const PlacedNodes placed = placeNodes(scene, {"mud", "water"}, state);
  const Nodes& nodes = state.nodes;
  nodes.checkConsistent();
  // left: 5 nodes; bottom: 9, of which the corner (0,0) is left's.
  ASSERT_EQ(placed.wallNodesPerPatch, (std::vector<std::size_t>{5, 8}));
  ASSERT_EQ(placed.particlesPerBody, (std::vector<std::size_t>{2 * 4}));
  ASSERT_EQ(nodes.size(), 5u + 8u + 8u);
  EXPECT_EQ(state.wallSegments.size(), 4u + 8u);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_EQ(nodes.id[i], std::int64_t(i));
    const bool wall = i < 13;
    EXPECT_EQ(nodes.isWall(i), wall);
    EXPECT_EQ(nodes.material[i], wall ? -1 : 1);
    EXPECT_EQ(nodes.patch[i] >= 0, wall);
    if (!wall) {
      EXPECT_EQ(nodes.u[i], Vector(0.5, 0));
    }
  }
  // The bottom's first segment starts at the shared corner node.
  EXPECT_EQ(state.wallSegments[4][0], 4);
  EXPECT_EQ(nodes.x[4], Vector(0, 0));
  EXPECT_EQ(nodes.patchNames, (std::vector<std::string>{"left", "bottom"}));
  EXPECT_EQ(nodes.materialNames, (std::vector<std::string>{"mud", "water"}));
}

TEST(Scene, NeighbouringBodiesShareOneRowOfParticles) {
  Scene scene;
  for (int k = 0; k < 2; ++k) {
    Body body;
    body.name = k ? "right" : "left";
    body.materialIndex = k;
    body.boundary = box(k, 0, k + 1, 1);
    body.spacing = 0.25;
    scene.bodies.push_back(body);
  }
  CaseState state;
  const PlacedNodes placed = placeNodes(scene, {"a", "b"}, state);
  EXPECT_EQ(placed.particlesPerBody, (std::vector<std::size_t>{25, 20}));
  for (std::size_t i = 0; i < state.nodes.size(); ++i)
    for (std::size_t j = i + 1; j < state.nodes.size(); ++j)
      ASSERT_GT((state.nodes.x[i] - state.nodes.x[j]).norm(), 0.2);
}

TEST(Scene, EmptyBodyIsAnInputError) {
  Scene scene;
  Body body;
  body.name = "sliver";
  body.keyPath = "bodies/sliver";
  body.boundary = box(0, 0, 1, 0.05);
  body.spacing = 0.25;
  scene.bodies = {body};
  // Its only lattice row sits on the wall, and its top side is closer than h/4 to it.
  scene.walls = {makeWall({{-1, 0}, {2, 0}}, 0.25)};
  CaseState state;
  try {
    placeNodes(scene, {"water"}, state);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "bodies/sliver");
    EXPECT_NE(std::string(e.what()).find("no particle fits"), std::string::npos);
  }
}

TEST(Scene, ArrangementNamesTheOffenders) {
  Scene scene;
  for (const char* name : {"first", "second"}) {
    Body body;
    body.name = name;
    body.keyPath = std::string("bodies/") + name;
    body.spacing = 0.1;
    scene.bodies.push_back(body);
  }
  scene.bodies[0].boundary = box(0, 0, 1, 1);
  scene.bodies[1].boundary = box(1, 0, 2, 1);  // touching: fine
  Wall floor = makeWall({{-1, 0}, {3, 0}}, 0.1);
  floor.name = "floor";
  scene.walls = {floor};
  EXPECT_NO_THROW(scene.checkArrangement());

  scene.bodies[1].boundary = box(0.5, 0, 2, 1);
  try {
    scene.checkArrangement();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'first' and 'second' overlap"), std::string::npos)
        << e.what();
  }

  scene.bodies[1].boundary = box(1, 0, 2, 1);
  scene.walls[0].points = {{-1, 0.5}, {0.5, 0.5}};  // into the first body
  try {
    scene.checkArrangement();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'first' crosses wall 'floor'"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.keyPath(), "bodies/first");
  }
}

namespace {

Scene readScene(const std::string& text) {
  return Scene::read(Dictionary::fromString(text, "blockPfemMeshDict"), {"water", "mud"});
}

std::string readError(const std::string& text) {
  try {
    readScene(text);
  } catch (const InputError& e) {
    return e.keyPath() + " | " + e.what();
  }
  return "no error";
}

}  // namespace

TEST(SceneRead, ReadsWallsBodiesDefaultsAndVariables) {
  const Scene scene = readScene(R"(
    H 0.2;                      // a user variable
    spacing 0.01;
    walls
    {
        floor { type wall; points ((0 0) (1 0)); }
        lid   { type wall; points ((0 1) (1 1) (1 2)); closed yes; spacing 0.05; }
    }
    bodies
    {
        pool  { material mud; shape box; min (0 0); max (0.5 $H); U (1 0); }
        wedge { material water; shape polygon; points ((0.6 0) (0.6 0.3) (0.9 0)); spacing 0.02; }
    }
  )");
  ASSERT_EQ(scene.walls.size(), 2u);
  EXPECT_FALSE(scene.alpha);
  EXPECT_EQ(scene.walls[0].name, "floor");
  EXPECT_FALSE(scene.walls[0].closed);
  EXPECT_DOUBLE_EQ(scene.walls[0].spacing, 0.01);
  EXPECT_TRUE(scene.walls[1].closed);
  EXPECT_DOUBLE_EQ(scene.walls[1].spacing, 0.05);
  EXPECT_EQ(scene.walls[1].keyPath, "walls/lid");

  ASSERT_EQ(scene.bodies.size(), 2u);
  const Body& pool = scene.bodies[0];
  EXPECT_EQ(pool.materialIndex, 1);
  EXPECT_EQ(pool.velocity, Vector(1, 0));
  EXPECT_DOUBLE_EQ(pool.area(), 0.5 * 0.2);
  EXPECT_GT(signedArea(pool.boundary), 0.0);
  const Body& wedge = scene.bodies[1];
  EXPECT_EQ(wedge.shape, BodyShape::polygon);
  EXPECT_EQ(wedge.velocity, Vector::Zero());
  EXPECT_DOUBLE_EQ(wedge.spacing, 0.02);
  EXPECT_GT(signedArea(wedge.boundary), 0.0);  // given clockwise, stored counter-clockwise
  EXPECT_NEAR(wedge.area(), 0.5 * 0.3 * 0.3, 1e-15);
}

TEST(SceneRead, BadEntriesNameTheirKeyPath) {
  const std::string walls = "walls { floor { type wall; points ((0 0) (1 0)); } }\n";
  const std::string box = "shape box; min (0 0); max (1 1);";
  auto body = [&](const std::string& inside) {
    return "spacing 0.1;\n" + walls + "bodies { b { " + inside + " } }";
  };
  struct Case {
    std::string text, says;
  };
  const std::vector<Case> cases{
      {body("material water; " + box + " spacing -1;"), "bodies/b/spacing | "},
      {body("material oil; " + box), "bodies/b/material | "},
      {body("material water; " + box + " colour red;"), "bodies/b/colour | "},
      {body("material water; shape circle;"), "bodies/b/shape | "},
      {body("material water; shape box; min (0 0); max (1 -1);"), "bodies/b/max | "},
      {body("material water; shape polygon; points ((0 0) (1 1) (1 0) (0 1));"),
       "bodies/b/points | "},
      {body("material water; shape polygon; points ((0 0) (1 0));"), "bodies/b/points | "},
      {body("material water; shape polygon; points ((0 0) (1 0) (2 0));"), "bodies/b/points | "},
      {"spacing 0.1;\nbodies { }", "bodies | "},
      {"spacing 0.1;\n" + walls, "bodies | "},
      {walls + "bodies { b { material water; " + box + " } }", "walls/floor/spacing | "},
      {"spacing 0.1; bodys { };\nbodies { b { material water; " + box + " } }", "bodys | "},
      {"spacing 0.1; alpha 0;\nbodies { b { material water; " + box + " } }", "alpha | "},
      {"spacing 0.1; walls { w { type wall; points ((0 0)); } }\nbodies { b { material water; " +
           box + " } }",
       "walls/w/points | "},
      {"spacing 0.1; walls { w { type wall; points ((0 0) (0 0) (1 0)); } }\nbodies { b { "
       "material water; " +
           box + " } }",
       "walls/w/points | "},
      // Sizes no machine could mesh, refused before any allocation (issue 12, rows 4 and 5).
      {body("material water; " + box + " spacing 1e-7;"), "bodies/b/spacing | "},
      {body("material water; " + box + " spacing 1e-300;"), "bodies/b/max | "},
      {"spacing 0.005; walls { w { type wall; points ((0 0) (1e6 0)); } }\nbodies { b { "
       "material water; " +
           box + " } }",
       "walls/w/spacing | "},
      {"spacing 0.1; walls { w { type wall; points ((0 0) (1e100 0)); } }\nbodies { b { "
       "material water; " +
           box + " } }",
       "walls/w/points | "},
      {body("material water; shape polygon; points ((0 0) (1e100 0) (0 1));"),
       "bodies/b/points | "},
  };
  for (const Case& c : cases) {
    const std::string error = readError(c.text);
    EXPECT_EQ(error.rfind(c.says, 0), 0u) << c.text << "\n-> " << error;
    EXPECT_NE(error.find("blockPfemMeshDict:"), std::string::npos) << error;
  }
}

// A body drawn against a sloping wall with coordinates rounded to 7 digits rests on it: its
// vertex within onWallTolerance h is put on the wall (and on its corner when that is as
// near); a body that really crosses the wall is refused.
TEST(SceneRead, VerticesWithinAFractionOfHOfAWallArePutOnIt) {
  const char* dictionary = R"(
    spacing 0.005;
    walls
    {
        bed   { type wall; points ((0 0) (0.1 0)); }
        slope { type wall; points ((0.1 0) (0.3598076211 0.15)); }
    }
    bodies
    {
        water { material water; shape polygon; points ((0 0) (0.1000000 0) (0.2732051 0.1) (0 0.1)); }
    }
  )";
  const Scene scene = readScene(dictionary);
  const Vector a(0.1, 0), b(0.3598076211, 0.15);
  const Vector& waterline = scene.bodies[0].boundary[2];
  EXPECT_LT(std::abs(cross(b - a, waterline - a)) / (b - a).norm(), 1e-15);
  EXPECT_LT((waterline - Vector(0.2732051, 0.1)).norm(), 1e-7);
  EXPECT_NO_THROW(scene.checkArrangement());

  // 0.05 h through the wall (5e-4 m along the surface) is a crossing, with the message of old.
  std::string crossing = dictionary;
  crossing.replace(crossing.find("0.2732051 0.1"), 13, "0.2737051 0.1");
  const Scene crossed = readScene(crossing);
  try {
    crossed.checkArrangement();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'water' crosses wall 'slope'"), std::string::npos)
        << e.what();
  }
}
