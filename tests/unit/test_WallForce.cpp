// The force of the flow on a wall (post/ImpactForce.hpp, forceOnWall): the reaction of the
// assembled momentum rows at the wall nodes; on a slip patch its tangential part is the slip
// law's lumped friction, on a freeSlip patch none, elsewhere the whole reaction's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fem/DofNumbering.hpp"
#include "fem/SystemAssembler.hpp"
#include "fem/WallConditions.hpp"
#include "io/Dictionary.hpp"
#include "post/ImpactForce.hpp"
#include "support/LatticeTank.hpp"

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
      s, [](std::size_t) { return 10.0; }, [](std::size_t) { return 1000.0; }, Vector(0, -9.81),
      [](std::size_t) { return true; }, walls);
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

// The force is the reaction of the solver's own momentum rows: on all the walls together it
// is the weight of the mesh's mass less what the particles' rows of the assembled residual
// f - A y (fem/SystemAssembler.hpp) leave unbalanced, Σ_e rho A_e b - Σ_particles r_a, for
// any state (here a jittered lattice with arbitrary velocities and pressures, no inertia:
// u^n = u). And water at rest on that mesh (p linear, u = 0) puts only the element stress,
// its hydrostatic pressure, on every segment: the rest of the reaction is zero.
TEST(WallForce, IsTheReactionOfTheAssembledMomentumRows) {
  LatticeTankOptions options;
  options.jitter = 0.2;
  CaseState s = makeLatticeTank(options);
  for (std::size_t n = 0; n < s.nodes.size(); ++n)
    if (!s.nodes.isWall(n)) {
      s.nodes.u[n] = Vector(std::sin(1.3 * n), std::cos(0.7 * n));
      // p = 0 on the free surface, as the solver imposes it.
      s.nodes.p[n] = s.nodes.flags[n] & NodeFlag::freeSurface ? 0.0 : 100 * std::sin(2.1 * n);
    }
  for (std::size_t n = 0; n < s.nodes.size(); ++n)
    if (s.nodes.isWall(n)) s.nodes.p[n] = 50 + 10 * std::cos(n);
  const double rho = 1000, eta = 0.3;
  const Vector b(0.5, -9.81);
  const fem::WallConditions noSlip(s.nodes.patchNames);
  const fem::DofNumbering dofs(noSlip.constraints(s.nodes), s.triangles);
  fem::SystemAssembler assembler;
  assembler.buildPattern(dofs, s.triangles);
  Eigen::VectorXd y(dofs.size()), r;
  for (std::size_t n = 0; n < s.nodes.size(); ++n)
    for (int c = 0; c < fem::dofsPerNode; ++c)
      if (const int d = dofs.dof(n, c); d >= 0)
        y[d] = c == fem::pressureComponent ? s.nodes.p[n] : s.nodes.u[n][c];
  const std::vector<double> density(s.triangles.size(), rho), viscosity(s.triangles.size(), eta);
  const fem::AssemblyParameters parameters{1e-3, b, 1.0, false};
  ASSERT_EQ(assembler.residual(s.nodes.x, s.nodes.u, density, viscosity, parameters, y, r), -1);
  Vector expected = Vector::Zero();
  for (const Triangle& t : s.triangles)
    expected += rho * triangleArea(s.nodes.x[t[0]], s.nodes.x[t[1]], s.nodes.x[t[2]]) * b;
  for (std::size_t n = 0; n < s.nodes.size(); ++n)
    for (int c = 0; c < dim; ++c)
      if (const int d = dofs.dof(n, c); d >= 0) expected[c] -= r[d];
  const WallForce all = forceOnWall(
      s, [&](std::size_t) { return eta; }, [&](std::size_t) { return rho; }, b,
      [](std::size_t) { return true; });
  EXPECT_NEAR(all.total.x(), expected.x(), 1e-10 * expected.norm());
  EXPECT_NEAR(all.total.y(), expected.y(), 1e-10 * expected.norm());
  EXPECT_GT(all.correction.norm(), 0.01 * all.total.norm());  // not the element stress

  // At rest: p = rho g (H - y), u = 0; each segment alone carries its pressure, p linear.
  // Not the segments at an end of a mesh edge between two wall nodes that is no segment (a
  // tank corner whose wall-only triangle the mesh leaves out): the water's pressure on that
  // edge is held by its two wall nodes, and so shared among their segments.
  const double H = options.rows * options.spacing, g = 9.81;  // p = 0 on the free surface
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    s.nodes.u[n] = Vector::Zero();
    s.nodes.p[n] = rho * g * (H - s.nodes.x[n].y());
  }
  std::vector<bool> atCutCorner(s.nodes.size(), false);
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], c = t[(k + 1) % 3];
      if (!s.nodes.isWall(a) || !s.nodes.isWall(c)) continue;
      const bool isSegment = std::any_of(
          s.wallSegments.begin(), s.wallSegments.end(),
          [&](const Segment& w) { return (w[0] == a && w[1] == c) || (w[0] == c && w[1] == a); });
      if (!isSegment) atCutCorner[a] = atCutCorner[c] = true;
    }
  int checked = 0;
  for (std::size_t k = 0; k < s.wallSegments.size(); ++k) {
    if (atCutCorner[s.wallSegments[k][0]] || atCutCorner[s.wallSegments[k][1]]) continue;
    const WallForce one = forceOnWall(
        s, [&](std::size_t) { return eta; }, [&](std::size_t) { return rho; }, Vector(0, -g),
        [&](std::size_t j) { return j == k; });
    EXPECT_LT(one.correction.norm(), 1e-9 * rho * g * H * options.spacing) << "segment " << k;
    EXPECT_EQ(one.total, one.pressure + one.viscous + one.correction);
    ++checked;
  }
  EXPECT_GT(checked, 8);
}
