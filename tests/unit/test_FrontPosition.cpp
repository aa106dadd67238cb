// The front of a material's main body (post/FrontPosition.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "post/FrontPosition.hpp"

using namespace pfem;

namespace {

// A two-triangle body at x in [0, 1], a drop at x = 3 meshed with two bed wall nodes only,
// and an isolated particle at x = 5.
struct Scene {
  Nodes nodes;
  std::vector<Triangle> triangles;
  Scene() {
    nodes.materialNames = {"water"};
    auto particle = [&](double x, double y) {
      nodes.add(Vector(x, y), Vector::Zero(), 0.1, int(nodes.size()), 0, -1, 0);
      return int(nodes.size()) - 1;
    };
    auto wall = [&](double x, double y) {
      nodes.add(Vector(x, y), Vector::Zero(), 0.1, int(nodes.size()), -1, 0, NodeFlag::wall);
      return int(nodes.size()) - 1;
    };
    const int a = particle(0, 0.1), b = particle(1, 0.1), c = particle(0, 1), d = particle(1, 1);
    triangles.push_back({a, b, c});
    triangles.push_back({b, d, c});
    const int w1 = wall(2.9, 0), w2 = wall(3.1, 0), drop = particle(3, 0.05);
    triangles.push_back({w1, w2, drop});
    const int w3 = wall(1.5, 0);
    triangles.push_back({b, w3, w1});  // the bed joins the body and the drop through walls
    particle(5, 0.5);
    nodes.flags.back() |= NodeFlag::isolated;
  }
};

}  // namespace

TEST(FrontPosition, MainBodyLeavesOutDropsJoinedOnlyThroughWallNodes) {
  const Scene s;
  const std::vector<char> body = mainBody(s.nodes, s.triangles, 0);
  ASSERT_EQ(body.size(), s.nodes.size());
  for (int n : {0, 1, 2, 3}) EXPECT_TRUE(body[n]) << n;
  for (std::size_t n = 4; n < s.nodes.size(); ++n) EXPECT_FALSE(body[n]) << n;
  EXPECT_DOUBLE_EQ(frontPosition(s.nodes, 0, Vector::Zero(), Vector(1, 0), body), 1.0);
  // Counting every meshed particle takes the drop, never the isolated particle.
  EXPECT_DOUBLE_EQ(frontPosition(s.nodes, 0, Vector::Zero(), Vector(1, 0)), 3.0);
  // Along -x from the origin (2, 0).
  EXPECT_DOUBLE_EQ(frontPosition(s.nodes, 0, Vector(2, 0), Vector(-1, 0), body), 2.0);
}

TEST(FrontPosition, NoMeshedParticleGivesMinusInfinity) {
  Scene s;
  s.triangles.clear();
  const std::vector<char> body = mainBody(s.nodes, s.triangles, 0);
  for (char b : body) EXPECT_FALSE(b);
  EXPECT_TRUE(std::isinf(frontPosition(s.nodes, 0, Vector::Zero(), Vector(1, 0), body)));
  // Another material's index counts nothing.
  EXPECT_TRUE(std::isinf(frontPosition(s.nodes, 1, Vector::Zero(), Vector(1, 0))));
}
