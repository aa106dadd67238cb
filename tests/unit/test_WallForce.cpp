// The force of the flow on a wall (post/ImpactForce.hpp, forceOnWall): on a slip patch its
// tangential part is the slip law's lumped friction, on a freeSlip patch none, elsewhere the
// element stress's; the normal part is the pressure's and the element stress's throughout.
#include <gtest/gtest.h>

#include "fem/WallConditions.hpp"
#include "io/Dictionary.hpp"
#include "post/ImpactForce.hpp"

using namespace pfem;

namespace {

// A bed of three wall nodes, x = 0, 1, 2, under two particles at height 1; the wall nodes
// slip at 0.3, 0.5 and 0.7 m/s along it, the particles move at 1 m/s.
CaseState bed() {
  CaseState s;
  s.nodes.patchNames = {"bed"};
  s.nodes.materialNames = {"water"};
  for (int k = 0; k < 3; ++k)
    s.nodes.add(Vector(k, 0), Vector(0.3 + 0.2 * k, 0), 1, k, -1, 0, NodeFlag::wall);
  s.nodes.add(Vector(0.5, 1), Vector(1, 0), 1, 3, 0, -1, NodeFlag::freeSurface);
  s.nodes.add(Vector(1.5, 1), Vector(1, 0), 1, 4, 0, -1, NodeFlag::freeSurface);
  s.nodes.p = {100, 200, 300, 0, 0};
  s.wallSegments = {{0, 1}, {1, 2}};
  s.triangles = {{0, 1, 3}, {1, 4, 3}, {1, 2, 4}};
  return s;
}

WallForce force(const CaseState& s, const fem::WallConditions* walls) {
  return forceOnWall(
      s, [](std::size_t) { return 10.0; }, [](std::size_t) { return true; }, walls);
}

fem::WallConditions conditions(const CaseState& s, const std::string& text) {
  const Dictionary dict = Dictionary::fromString(text, "wallConditions");
  return fem::WallConditions::read(&dict, s);
}

}  // namespace

// beta = 0.01 m/(Pa s), tau0 = 2 Pa: c(u) = 100 + 2/|u| Pa s/m on half a metre at each end
// of each segment: 0.5 (30 + 2) + 2 x 0.5 (50 + 2) + 0.5 (70 + 2) = 104 N/m along the bed.
TEST(WallForce, SlipPatchTangentialForceIsTheSlipLawsLumpedFriction) {
  const CaseState s = bed();
  const WallForce element = force(s, nullptr);
  const fem::WallConditions slip = conditions(s, "bed { type slip; beta 0.01; tau0 2; }");
  const WallForce law = force(s, &slip);
  EXPECT_NEAR(law.total.x(), 104.0, 1e-12);
  EXPECT_NEAR(law.viscous.x(), 104.0, 1e-12);
  EXPECT_NE(element.total.x(), law.total.x());
  // The normal part is unchanged: pressure (-(150 + 250) on the wall, down) and tau_yy.
  EXPECT_DOUBLE_EQ(law.total.y(), element.total.y());
  EXPECT_DOUBLE_EQ(law.pressure.y(), -400.0);
  EXPECT_DOUBLE_EQ(law.wettedLength, 2.0);
}

TEST(WallForce, FreeSlipPatchCarriesNoTangentialForce) {
  const CaseState s = bed();
  const fem::WallConditions freeSlip = conditions(s, "bed { type freeSlip; }");
  const WallForce f = force(s, &freeSlip);
  EXPECT_EQ(f.total.x(), 0.0);
  EXPECT_DOUBLE_EQ(f.total.y(), force(s, nullptr).total.y());
}

// noSlip (named or not) keeps the element stress: the force of the walls without conditions.
TEST(WallForce, NoSlipPatchKeepsTheElementStress) {
  const CaseState s = bed();
  const fem::WallConditions noSlip = conditions(s, "bed { type noSlip; }");
  const WallForce element = force(s, nullptr), f = force(s, &noSlip);
  EXPECT_EQ(f.total, element.total);
  EXPECT_NE(element.viscous.x(), 0.0);
}
