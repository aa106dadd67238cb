// Particles never end a step inside or behind a wall; particles leaving the domain are
// removed and counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
  // Its volume, h^2, for the audit (it leaves the volume correction's reference).
  ASSERT_EQ(r.removedVolume.size(), 1u);
  EXPECT_DOUBLE_EQ(r.removedVolume[0], 0.1 * 0.1);
  EXPECT_EQ(s.nodes.size(), 3u);
  EXPECT_EQ(s.wallSegments.size(), 2u);
}

TEST(ParticleMotion, DefaultDomainIsTheWallsBoxGrownByAQuarter) {
  CaseState s = floorAndParticle(Vector(0.5, 0.5), Vector::Zero());
  ParticleMotion motion(s, 0.05, std::nullopt);
  EXPECT_NEAR(motion.domain().min.x(), -0.25, 1e-12);
  EXPECT_NEAR(motion.domain().max.x(), 1.25, 1e-12);
}

// The guard on a bank at 30 degrees and on a curved wall (a polyline arc): a path through
// the wall stops on the fluid side at the clearance, with no velocity left into the wall; a
// particle sliding along the bank farther than the clearance is not touched.
TEST(ParticleMotion, InclinedAndCurvedWallsKeepParticlesOnTheFluidSide) {
  const double h = 0.1, clearance = 0.15;
  const Vector along(std::cos(M_PI / 6), std::sin(M_PI / 6)), normal(-along.y(), along.x());
  CaseState s;
  s.nodes.materialNames = {"water"};
  s.nodes.patchNames = {"bank"};
  for (int k = 0; k <= 10; ++k)
    s.nodes.add(0.1 * k * along, Vector::Zero(), h, k, -1, 0, NodeFlag::wall);
  for (int k = 0; k < 10; ++k) s.wallSegments.push_back({k, k + 1});
  const std::size_t diving =
      s.nodes.add(0.5 * along + 0.05 * normal, -20 * normal, h, 11, 0, -1, 0);
  const std::size_t sliding =
      s.nodes.add(0.2 * along + 0.3 * h * normal, 5 * along, h, 12, 0, -1, 0);
  ParticleMotion motion(s, clearance, DomainBox{Vector(-5, -5), Vector(5, 5)});
  const MotionReport r = motion.move(s, 0.01);
  EXPECT_EQ(r.wallCorrections, 1u);
  EXPECT_NEAR(s.nodes.x[diving].dot(normal), clearance * h, 1e-12);
  EXPECT_GE(s.nodes.u[diving].dot(normal), -1e-12);
  EXPECT_NEAR(s.nodes.x[sliding].dot(normal), 0.3 * h, 1e-12);
  EXPECT_NEAR(s.nodes.x[sliding].dot(along), 0.25, 1e-12);

  // A bowl: the lower half of a circle of radius 1 in 24 segments; particles thrown at it
  // from the inside in every direction end inside it, at least the clearance from it.
  CaseState bowl;
  bowl.nodes.materialNames = {"water"};
  bowl.nodes.patchNames = {"bowl"};
  for (int k = 0; k <= 24; ++k) {
    const double angle = M_PI + M_PI * k / 24;
    bowl.nodes.add(Vector(std::cos(angle), std::sin(angle)), Vector::Zero(), h, k, -1, 0,
                   NodeFlag::wall);
    if (k > 0) bowl.wallSegments.push_back({k - 1, k});
  }
  for (int k = 0; k < 36; ++k) {
    const double angle = M_PI + M_PI * (k + 0.5) / 36;
    bowl.nodes.add(0.8 * Vector(std::cos(angle), std::sin(angle)),
                   30 * Vector(std::cos(angle), std::sin(angle)), h, 25 + k, 0, -1, 0);
  }
  ParticleMotion bowlMotion(bowl, clearance, DomainBox{Vector(-5, -5), Vector(5, 5)});
  EXPECT_EQ(bowlMotion.move(bowl, 0.01).wallCorrections, 36u);
  for (std::size_t i = 25; i < bowl.nodes.size(); ++i) {
    EXPECT_LT(bowl.nodes.x[i].norm(), 1.0) << i;
    double toWall = 1e300;
    for (const auto& [a, b] : bowl.wallSegments) {
      const Vector w = bowl.nodes.x[b] - bowl.nodes.x[a];
      const double t =
          std::clamp((bowl.nodes.x[i] - bowl.nodes.x[a]).dot(w) / w.squaredNorm(), 0.0, 1.0);
      toWall = std::min(toWall, (bowl.nodes.x[i] - bowl.nodes.x[a] - t * w).norm());
    }
    EXPECT_GE(toWall, clearance * h * (1 - 1e-9)) << i;
  }
}
