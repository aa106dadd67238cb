// Wall conditions per patch, the constraints they give the numbering, and the wall normals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/InputError.hpp"
#include "fem/DofNumbering.hpp"
#include "fem/SystemAssembler.hpp"
#include "fem/WallConditions.hpp"
#include "fem/WallNormals.hpp"
#include "support/LatticeTank.hpp"

using namespace pfem;
using namespace pfem::fem;

namespace {
// A tank polyline as blockPfemMeshDict gives it: down the left wall, along the bed, up the
// right wall (the fluid on its left), three nodes each side, and a particle inside.
CaseState tank() {
  CaseState s;
  s.nodes.patchNames = {"tank"};
  s.nodes.materialNames = {"water"};
  const Vector points[] = {{0, 1}, {0, 0}, {1, 0}, {2, 0}, {2, 1}};
  for (int k = 0; k < 5; ++k) s.nodes.add(points[k], Vector::Zero(), 1, k, -1, 0, NodeFlag::wall);
  for (int k = 0; k < 4; ++k) s.wallSegments.push_back({k, k + 1});
  s.nodes.add(Vector(1, 0.5), Vector::Zero(), 1, 5, 0, -1, NodeFlag::freeSurface);
  return s;
}
}  // namespace

TEST(WallNormals, PointIntoTheFluidAndBisectCorners) {
  CaseState s = tank();
  const WallNormals normals(s);
  EXPECT_EQ(normals.normal(0), Vector(1, 0));   // left wall
  EXPECT_EQ(normals.normal(2), Vector(0, 1));   // bed
  EXPECT_EQ(normals.normal(4), Vector(-1, 0));  // right wall
  const double r = std::sqrt(0.5);
  EXPECT_NEAR((normals.normal(1) - Vector(r, r)).norm(), 0.0, 1e-15);  // bottom-left corner
  EXPECT_NEAR((normals.normal(3) - Vector(-r, r)).norm(), 0.0, 1e-15);
  EXPECT_EQ(normals.normal(5), Vector::Zero());  // a particle
  // Kept by node id: a reorder does not change which node has which normal.
  reorderNodes(s, {5, 4, 3, 2, 1, 0});
  const std::vector<Vector> perNode = normals.ofNodes(s.nodes);
  EXPECT_EQ(perNode[1], Vector(-1, 0));  // node id 4
  EXPECT_EQ(perNode[0], Vector::Zero());
}

TEST(WallConditions, NoSlipFixesTheVelocityAndTheFreeSurfaceThePressure) {
  const CaseState s = tank();
  const std::vector<NodeConstraint> c = WallConditions(s.nodes.patchNames).constraints(s.nodes);
  for (int n = 0; n < 5; ++n) {
    EXPECT_TRUE(c[n].isFixed(0) && c[n].isFixed(1)) << n;
    EXPECT_FALSE(c[n].isFixed(pressureComponent)) << n;  // walls keep their pressure
  }
  EXPECT_FALSE(c[5].isFixed(0));
  EXPECT_TRUE(c[5].isFixed(pressureComponent));
}

TEST(WallConditions, ReadFromTheCaseWithDidYouMean) {
  const std::vector<std::string> patches{"tank", "lid"};
  CaseState s = tank();
  s.nodes.patchNames = patches;
  const Dictionary good = Dictionary::fromString("tank { type noSlip; }", "wallConditions");
  EXPECT_EQ(WallConditions::read(&good, s)[0].type(), "noSlip");
  EXPECT_EQ(WallConditions::read(&good, s)[1].type(), "noSlip");  // not named: noSlip
  EXPECT_EQ(WallConditions::read(nullptr, s)[0].type(), "noSlip");
  struct Case {
    std::string text, keyPath, says;
  };
  for (const Case& c :
       std::vector<Case>{{"tnak { type noSlip; }", "tnak", "did you mean 'tank'?"},
                         {"tank { type noslip; }", "tank/type", "did you mean 'noSlip'?"},
                         {"tank { type noSlip; beta 1; }", "tank/beta", "unknown key"}}) {
    try {
      const Dictionary dict = Dictionary::fromString(c.text, "wallConditions");
      WallConditions::read(&dict, s);
      ADD_FAILURE() << "no InputError for " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.keyPath(), c.keyPath) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}

TEST(DofNumbering, NumbersTheValuesTheConstraintsLeaveFree) {
  const CaseState s = makeLatticeTank(LatticeTankOptions{});
  const DofNumbering dofs(WallConditions().constraints(s.nodes), s.triangles);
  int expected = 0;
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    if (!dofs.isActive(n)) continue;
    const bool wall = s.nodes.isWall(n), surface = s.nodes.flags[n] & NodeFlag::freeSurface;
    EXPECT_EQ(dofs.dof(n, 0) >= 0, !wall) << n;
    EXPECT_EQ(dofs.dof(n, pressureComponent) >= 0, wall || !surface) << n;
    expected += (wall ? 0 : dim) + (wall || !surface ? 1 : 0);
  }
  EXPECT_EQ(dofs.size(), expected);
}

TEST(WallNormals, CornersWhereTheWallsTurnByMoreThan30Degrees) {
  CaseState s = tank();
  // A bend of 20 degrees between the bed's two segments at node 2: not a corner.
  s.nodes.x[3] = s.nodes.x[2] + Vector(std::cos(0.349), std::sin(0.349));
  const WallNormals normals(s);
  EXPECT_TRUE(normals.isCorner(1));
  EXPECT_FALSE(normals.isCorner(2));
  EXPECT_FALSE(normals.isCorner(0));  // an end of the polyline: one segment
  EXPECT_FALSE(normals.isCorner(5));  // a particle
}

namespace {
// The patches of tank() renamed, with constant/wallConditions `text`.
WallConditions readConditions(const std::string& text,
                              std::vector<std::string> patches = {"tank"}) {
  CaseState s = tank();
  s.nodes.patchNames = std::move(patches);
  const Dictionary dict = Dictionary::fromString(text, "wallConditions");
  return WallConditions::read(&dict, s);
}
}  // namespace

TEST(WallConditions, ReadsSlipAndFreeSlipWithRegexKeys) {
  const WallConditions c = readConditions(
      "\"(bed|bank)\" { type slip; beta [-1 2 1 0 0 0 0] 0.01; tau0 [1 -1 -2 0 0 0 0] 20; }\n"
      "lid { type freeSlip; }\n",
      {"tank", "bed", "bank", "lid"});
  EXPECT_EQ(c[0].type(), "noSlip");
  for (int patch : {1, 2}) {
    ASSERT_EQ(c[patch].type(), "slip");
    const SlipLaw* law = c[patch].friction();
    ASSERT_NE(law, nullptr);
    EXPECT_DOUBLE_EQ(law->inverseBeta, 100.0);
    EXPECT_EQ(law->tau0, 20.0);
    EXPECT_EQ(law->stickVelocity, Slip::defaultStickVelocity);
  }
  EXPECT_EQ(c[3].type(), "freeSlip");
  EXPECT_EQ(c[3].friction(), nullptr);
  EXPECT_TRUE(c.anySlip());
  EXPECT_FALSE(readConditions("tank { type noSlip; }").anySlip());
}

TEST(WallConditions, RefusesBadSlipInputWithFileLineAndKey) {
  struct Case {
    std::string text, keyPath, says;
    int line;
  };
  for (const Case& c : std::vector<Case>{
           {"tank\n{\n  type slip;\n  beta -1e-3;\n}", "tank/beta", "must be >= 0", 4},
           {"tank { type slip; beta 1e-3;\n tau0 -5; }", "tank/tau0", "must be >= 0", 2},
           {"tank { type slip; beta 1e-3; tau0 [0 1 -1 0 0 0 0] 5; }", "tank/tau0",
            "wrong dimensions", 1},
           {"tank { type slip; beta [1 -1 -1 0 0 0 0] 5; }", "tank/beta", "wrong dimensions", 1},
           {"tank { type slip; }", "tank/beta", "missing required key 'beta'", 1},
           {"tank { type slip; beta 1; stickVelocity 0; }", "tank/stickVelocity", "> 0", 1},
           {"tank { type freeSlip; beta 1; }", "tank/beta", "unknown key", 1},
           {"tank { type fre; }", "tank/type", "valid words are: noSlip, slip, freeSlip", 1},
           {"\"ta.k\" { type slip; beta 1; }\n\"lid.*\" { type freeSlip; }", "lid.*",
            "matches none of the valid keys", 2},
           {"tnak { type slip; beta 1; }", "tnak", "did you mean 'tank'?", 1}}) {
    try {
      readConditions(c.text);
      ADD_FAILURE() << "no InputError for " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.keyPath(), c.keyPath) << e.what();
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find("wallConditions:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}

TEST(WallConditions, SlipNodesAreRotatedAndCornersHeld) {
  CaseState s = tank();
  s.triangles = {{1, 2, 5}, {2, 3, 5}, {0, 1, 5}, {3, 4, 5}};
  const Dictionary dict = Dictionary::fromString("tank { type slip; beta 0.5; }", "wallConditions");
  const WallConditions conditions = WallConditions::read(&dict, s);
  const std::vector<NodeConstraint> c = conditions.constraints(s.nodes);
  for (int corner : {1, 3}) {
    EXPECT_FALSE(c[corner].isRotated());
    EXPECT_TRUE(c[corner].isFixed(0) && c[corner].isFixed(1));
  }
  for (int n : {0, 2, 4}) {
    EXPECT_TRUE(c[n].isRotated()) << n;
    EXPECT_TRUE(c[n].isFixed(0) && !c[n].isFixed(1)) << n;
  }
  EXPECT_EQ(c[2].normal, Vector(0, 1));
  // The friction: half of each wetted segment of the patch to each slip end (corners hold).
  const SlipBoundary boundary = conditions.slipBoundary(s.nodes, s.triangles, c);
  ASSERT_EQ(boundary.friction.size(), 3u);
  EXPECT_EQ(boundary.friction[0].node, 0);
  EXPECT_DOUBLE_EQ(boundary.friction[0].length, 0.5);
  EXPECT_EQ(boundary.friction[1].node, 2);
  EXPECT_DOUBLE_EQ(boundary.friction[1].length, 1.0);
  EXPECT_DOUBLE_EQ(boundary.friction[1].law.inverseBeta, 2.0);
  EXPECT_EQ(boundary.edges.size(), 4u);
  // beta = 0 is noSlip.
  const Dictionary zero = Dictionary::fromString("tank { type slip; beta 0; }", "wallConditions");
  EXPECT_FALSE(WallConditions::read(&zero, s).constraints(s.nodes)[2].isRotated());
}

TEST(SlipLaw, RegularizedThresholdBoundsTheStickVelocity) {
  const SlipLaw law{100.0, 20.0, 1e-4};
  // Sliding: tau = u / beta + tau0 sign(u).
  EXPECT_DOUBLE_EQ(law.coefficient(0.5) * 0.5, 100.0 * 0.5 + 20.0);
  EXPECT_DOUBLE_EQ(law.coefficient(-0.5) * -0.5, -(100.0 * 0.5 + 20.0));
  // Below the stick velocity the traction is linear in u: a stress below tau0 moves the
  // node by less than the stick velocity.
  const double u = 10.0 / law.coefficient(1e-5);
  EXPECT_LT(std::abs(u), 1e-4);
  const SlipLaw linear{100.0, 0.0, 1e-4};
  EXPECT_DOUBLE_EQ(linear.coefficient(0.0), 100.0);
}

TEST(DofNumbering, RotatedNodesKeepTheirTangentialVelocity) {
  LatticeTankOptions options;
  options.velocity = Vector(0.3, -0.1);
  CaseState s = makeLatticeTank(options);
  const Dictionary dict = Dictionary::fromString("walls { type freeSlip; }", "wallConditions");
  const WallConditions conditions = WallConditions::read(&dict, s);
  const std::vector<NodeConstraint> c = conditions.constraints(s.nodes);
  const DofNumbering dofs(c, s.triangles);
  ASSERT_TRUE(dofs.anyRotated());
  int rotated = 0, expected = 0;
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    if (!dofs.isActive(n)) continue;
    const bool wall = s.nodes.isWall(n), surface = s.nodes.flags[n] & NodeFlag::freeSurface;
    if (c[n].isRotated()) {
      ++rotated;
      EXPECT_LT(dofs.dof(n, 0), 0);
      EXPECT_GE(dofs.dof(n, 1), 0);
      const Vector u(0.7, -0.2);
      const Vector v = dofs.toUnknowns(n, u);
      EXPECT_NEAR(v[0], u.dot(c[n].normal), 1e-15);
      EXPECT_NEAR((dofs.fromUnknowns(n, v) - u).norm(), 0.0, 1e-15);
    }
    expected += (wall ? (c[n].isRotated() ? 1 : 0) : dim) + (wall || !surface ? 1 : 0);
  }
  EXPECT_GT(rotated, 5);
  EXPECT_EQ(dofs.size(), expected);
  EXPECT_EQ(dofs.toUnknowns(s.nodes.size() - 1, Vector(1, 2)), Vector(1, 2));  // a particle
}

// The assembled system with slip nodes (rotated element systems, friction with a threshold,
// the pressure's wall term) equals the matrix-free residual, and stays symmetric without
// the inertia term of the stabilization (so LDL^T still serves).
TEST(SlipAssembly, MatrixFreeResidualEqualsAssembledOneAndStaysSymmetric) {
  LatticeTankOptions options;
  options.jitter = 0.2;
  CaseState s = makeLatticeTank(options);
  const Dictionary dict = Dictionary::fromString(
      "walls { type slip; beta 1e-2; tau0 5; stickVelocity 1e-3; }", "wallConditions");
  const WallConditions conditions = WallConditions::read(&dict, s);
  const std::vector<NodeConstraint> c = conditions.constraints(s.nodes);
  const DofNumbering dofs(c, s.triangles);
  SystemAssembler assembler;
  const SlipBoundary boundary = conditions.slipBoundary(s.nodes, s.triangles, c);
  ASSERT_FALSE(boundary.friction.empty());
  assembler.buildPattern(dofs, s.triangles, boundary);
  std::vector<Vector> velocity(s.nodes.size());
  for (std::size_t n = 0; n < velocity.size(); ++n) velocity[n] = Vector(0.01 * n, -0.2);
  const std::vector<double> density(s.triangles.size(), 1000), viscosity(s.triangles.size(), 0.3);
  Eigen::VectorXd y(dofs.size());
  for (Eigen::Index k = 0; k < y.size(); ++k) y[k] = std::sin(1.7 * k) * 1e-3 * (k % 3 + 1);
  for (bool inertia : {false, true}) {
    const AssemblyParameters parameters{1e-3, Vector(0, -9.81), 1.0, inertia};
    EXPECT_THROW(assembler.assemble(s.nodes.x, velocity, density, viscosity, parameters),
                 std::logic_error);  // the threshold needs the iterate
    ASSERT_EQ(assembler.assemble(s.nodes.x, velocity, density, viscosity, parameters, &y), -1);
    const Eigen::VectorXd assembled = assembler.rhs() - assembler.matrix() * y;
    const Eigen::MatrixXd A(assembler.matrix());
    if (!inertia) {
      EXPECT_LT((A - A.transpose()).norm() / A.norm(), 1e-15);
    }
    Eigen::VectorXd r;
    ASSERT_EQ(assembler.residual(s.nodes.x, velocity, density, viscosity, parameters, y, r), -1);
    EXPECT_LT((r - assembled).lpNorm<Eigen::Infinity>(),
              1e-12 * assembled.lpNorm<Eigen::Infinity>());
  }
}

// The departure velocity of a slip node: u^n where its fluid was, dt u^n upstream along the
// wall, interpolated between the node and its upstream neighbour, tangentially.
TEST(WallConditions, DepartureVelocityIsTakenUpstreamAlongTheWall) {
  CaseState s = makeLatticeTank(LatticeTankOptions{});  // h = 0.1, bed nodes at y = 0
  const Dictionary dict = Dictionary::fromString("walls { type freeSlip; }", "wallConditions");
  const WallConditions conditions = WallConditions::read(&dict, s);
  const std::vector<NodeConstraint> c = conditions.constraints(s.nodes);
  const DofNumbering dofs(c, s.triangles);
  for (std::size_t n = 0; n < s.nodes.size(); ++n)
    s.nodes.u[n] = Vector(1.0 + 2.0 * s.nodes.x[n].x(), s.nodes.isWall(n) ? 0.0 : 0.3);
  const std::vector<WallNeighbours> along = conditions.neighboursAlongWalls(s.nodes, c);
  std::vector<Vector> velocity = s.nodes.u;
  const double dt = 0.02;
  departureVelocities(along, dofs, s.nodes, dt, velocity);
  int checked = 0;
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    if (!c[n].isRotated() || !dofs.isActive(n) || s.nodes.x[n].y() != 0.0) continue;
    // The bed's upstream neighbour is h to the left: u = 1 + 2x is linear along it.
    const double x = s.nodes.x[n].x(), travel = dt * s.nodes.u[n].x();
    EXPECT_NEAR(velocity[n].x(), 1.0 + 2.0 * (x - travel), 1e-14) << "x = " << x;
    EXPECT_NEAR(velocity[n].y(), 0.0, 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 2);
  for (std::size_t n = 0; n < s.nodes.size(); ++n)
    if (!s.nodes.isWall(n)) {
      EXPECT_EQ(velocity[n], s.nodes.u[n]);  // particles move with theirs
    }
}
