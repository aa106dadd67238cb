// Wall conditions per patch, the constraints they give the numbering, and the wall normals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/InputError.hpp"
#include "fem/DofNumbering.hpp"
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
