// Particles never end a step inside or behind a wall; particles leaving the domain are
// removed and counted.
#include <gtest/gtest.h>

#include "solve/ParticleMotion.hpp"

using namespace pfem;

namespace {
// A floor from (0,0) to (1,0) made of two wall segments, and one particle above it.
CaseState floorAndParticle(const Vector& x, const Vector& u) {
  CaseState s;
  s.nodes.materialNames = {"water"};
  s.nodes.patchNames = {"floor"};
  s.nodes.add(Vector(0, 0), Vector::Zero(), 0.1, 0, -1, 0, NodeFlag::wall);
  s.nodes.add(Vector(0.5, 0), Vector::Zero(), 0.1, 1, -1, 0, NodeFlag::wall);
  s.nodes.add(Vector(1, 0), Vector::Zero(), 0.1, 2, -1, 0, NodeFlag::wall);
  s.nodes.add(x, u, 0.1, 3, 0, -1, 0);
  s.wallSegments = {{0, 1}, {1, 2}};
  return s;
}
}  // namespace

TEST(ParticleMotion, FreeMotionIsExact) {
  CaseState s = floorAndParticle(Vector(0.3, 0.5), Vector(1.0, 2.0));
  ParticleMotion motion(s, 0.05, std::nullopt);
  const MotionReport r = motion.move(s, 0.01);
  EXPECT_EQ(r.wallCorrections, 0u);
  EXPECT_DOUBLE_EQ(s.nodes.x[3].x(), 0.31);
  EXPECT_DOUBLE_EQ(s.nodes.x[3].y(), 0.52);
  EXPECT_EQ(s.nodes.x[0], Vector(0, 0));  // wall nodes never move
}

TEST(ParticleMotion, PathThroughTheWallStopsOnTheFluidSide) {
  CaseState s = floorAndParticle(Vector(0.3, 0.05), Vector(0.0, -10.0));
  ParticleMotion motion(s, 0.05, std::nullopt);
  const MotionReport r = motion.move(s, 0.01);  // would end at y = -0.05
  EXPECT_EQ(r.wallCorrections, 1u);
  EXPECT_GE(s.nodes.x[3].y(), 0.05 * 0.1 * (1 - 1e-12));  // clearance h/20 above the floor
  EXPECT_GE(s.nodes.u[3].y(), 0.0);                       // no velocity left into the wall
  EXPECT_NEAR(s.nodes.x[3].x(), 0.3, 1e-12);
}

TEST(ParticleMotion, ParticleTooCloseIsPushedToTheClearance) {
  CaseState s = floorAndParticle(Vector(0.7, 0.004), Vector(0.0, -0.1));
  ParticleMotion motion(s, 0.05, std::nullopt);
  motion.move(s, 0.01);  // ends at y = 0.003 < 0.005
  EXPECT_NEAR(s.nodes.x[3].y(), 0.005, 1e-12);
}

TEST(ParticleMotion, LeavingTheDomainRemovesTheParticle) {
  CaseState s = floorAndParticle(Vector(0.5, 0.5), Vector(100.0, 0.0));
  ParticleMotion motion(s, 0.05, DomainBox{Vector(-1, -1), Vector(2, 2)});
  const MotionReport r = motion.move(s, 0.1);
  EXPECT_EQ(r.removed, 1u);
  EXPECT_EQ(s.nodes.size(), 3u);
  EXPECT_EQ(s.wallSegments.size(), 2u);
}

TEST(ParticleMotion, DefaultDomainIsTheWallsBoxGrownByAQuarter) {
  CaseState s = floorAndParticle(Vector(0.5, 0.5), Vector::Zero());
  ParticleMotion motion(s, 0.05, std::nullopt);
  EXPECT_NEAR(motion.domain().min.x(), -0.25, 1e-12);
  EXPECT_NEAR(motion.domain().max.x(), 1.25, 1e-12);
}
