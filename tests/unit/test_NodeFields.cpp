// The fields of Nodes, declared once: merging, inserting, reordering and compacting treat
// each as its declaration says, history included.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/CaseState.hpp"

using namespace pfem;

namespace {
// Two particles and a wall node, with an elastic stress in use.
Nodes threeNodes() {
  Nodes n;
  n.materialNames = {"water", "mud"};
  n.add(Vector(0, 0), Vector(1, 0), 0.1, 10, 0, -1, NodeFlag::freeSurface);
  n.add(Vector(1, 0), Vector(3, 2), 0.3, 11, 1, -1, 0);
  n.elasticStress.assign(2, {0.0, 0.0, 0.0});
  n.add(Vector(2, 0), Vector::Zero(), 0.2, 12, -1, 0, NodeFlag::wall);  // gets a zero stress
  n.p = {100.0, 300.0, 0.0};
  n.elasticStress[0] = {1.0, 2.0, 3.0};
  n.elasticStress[1] = {3.0, 4.0, 5.0};
  return n;
}
}  // namespace

TEST(NodeFields, EachArrayIsDeclaredOnceWithItsName) {
  std::set<std::string> names;
  int history = 0;
  Nodes::forEachField([&](const auto& field) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    history += field.history;
  });
  EXPECT_EQ(names, (std::set<std::string>{"", "nodeId", "U", "p", "h", "material", "patch", "flags",
                                          "elasticStress"}));
  EXPECT_EQ(history, 1);
}

TEST(NodeFields, MergeTakesTheMeansAndKeepsTheSurvivorsIdentity) {
  Nodes n = threeNodes();
  ASSERT_EQ(n.elasticStress.size(), 3u);
  EXPECT_EQ(n.elasticStress[2], (std::array<double, 3>{0, 0, 0}));
  n.merge(0, 1);
  EXPECT_EQ(n.x[1], Vector(0.5, 0));
  EXPECT_EQ(n.u[1], Vector(2, 1));
  EXPECT_EQ(n.p[1], 200.0);
  EXPECT_EQ(n.elasticStress[1], (std::array<double, 3>{2, 3, 4}));
  EXPECT_EQ(n.h[1], 0.3);  // the survivor's own
  EXPECT_EQ(n.id[1], 11);
  EXPECT_EQ(n.material[1], 1);
  EXPECT_EQ(n.flags[1], 0);
  EXPECT_EQ(n.x[0], Vector(0, 0));  // the merged particle is left for the caller to remove
}

TEST(NodeFields, InsertedParticleIsTheMidpointWithTheOwnersMaterial) {
  Nodes n = threeNodes();
  const std::size_t k = n.insertBetween(1, 2, 1, 42);
  EXPECT_EQ(k, 3u);
  n.checkConsistent();
  EXPECT_EQ(n.x[k], Vector(1.5, 0));
  EXPECT_EQ(n.u[k], Vector(1.5, 1));
  EXPECT_EQ(n.p[k], 150.0);
  EXPECT_DOUBLE_EQ(n.h[k], 0.25);
  EXPECT_EQ(n.elasticStress[k], (std::array<double, 3>{1.5, 2, 2.5}));
  EXPECT_EQ(n.id[k], 42);
  EXPECT_EQ(n.material[k], 1);
  EXPECT_EQ(n.patch[k], -1);  // a particle
  EXPECT_EQ(n.flags[k], 0);   // the mesher flags it
}

TEST(NodeFields, ReorderAndCompactMoveEveryFieldWithItsNode) {
  CaseState state;
  state.nodes = threeNodes();
  reorderNodes(state, {2, 0, 1});
  const Nodes& n = state.nodes;
  EXPECT_EQ(n.id, (std::vector<std::int64_t>{12, 10, 11}));
  EXPECT_EQ(n.p, (std::vector<double>{0, 100, 300}));
  EXPECT_EQ(n.elasticStress[2], (std::array<double, 3>{3, 4, 5}));
  EXPECT_EQ(n.flags[0], NodeFlag::wall);
  state.nodes.compact({true, false, true});
  EXPECT_EQ(n.id, (std::vector<std::int64_t>{12, 11}));
  EXPECT_EQ(n.elasticStress[1], (std::array<double, 3>{3, 4, 5}));
  n.checkConsistent();
  // Without the history in use, it stays empty through every operation.
  Nodes plain;
  plain.add(Vector(0, 0), Vector::Zero(), 0.1, 0, 0, -1, 0);
  plain.add(Vector(1, 0), Vector::Zero(), 0.1, 1, 0, -1, 0);
  plain.insertBetween(0, 1, 0, 2);
  plain.merge(0, 1);
  plain.permute({2, 1, 0});
  EXPECT_TRUE(plain.elasticStress.empty());
  plain.checkConsistent();
}
