// Remeshing on distortion and on new contacts, not every step.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/RemeshCriterion.hpp"

using namespace pfem;

namespace {
// Two triangles of a unit square made of particles.
CaseState square(double h) {
  CaseState s;
  s.nodes.materialNames = {"water"};
  s.nodes.add(Vector(0, 0), Vector::Zero(), h, 0, 0, -1, NodeFlag::freeSurface);
  s.nodes.add(Vector(1, 0), Vector::Zero(), h, 1, 0, -1, NodeFlag::freeSurface);
  s.nodes.add(Vector(1, 1), Vector::Zero(), h, 2, 0, -1, NodeFlag::freeSurface);
  s.nodes.add(Vector(0, 1), Vector::Zero(), h, 3, 0, -1, NodeFlag::freeSurface);
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  return s;
}
}  // namespace

TEST(RemeshCriterion, ShapeQualityIsOneForEquilateralAndSignedForInverted) {
  const Vector a(0, 0), b(1, 0), c(0.5, std::sqrt(3.0) / 2);
  EXPECT_NEAR(shapeQuality(a, b, c), 1.0, 1e-14);
  EXPECT_NEAR(shapeQuality(a, c, b), -1.0, 1e-14);
  EXPECT_NEAR(shapeQuality(Vector(0, 0), Vector(1, 0), Vector(0, 1)), std::sqrt(3.0) / 2, 1e-14);
}

TEST(RemeshCriterion, UndistortedMeshIsKept) {
  CaseState s = square(1.0);
  RemeshingControls controls;
  RemeshCriterion criterion(controls);
  criterion.meshChanged(s.nodes, s.triangles);
  for (auto& x : s.nodes.x) x += Vector(0.3, -0.2);  // a rigid translation
  EXPECT_FALSE(criterion.needsRemesh(s.nodes, s.triangles)) << criterion.reason();
}

TEST(RemeshCriterion, DistortionAndInversionTrigger) {
  CaseState s = square(1.0);
  RemeshingControls controls;
  RemeshCriterion criterion(controls);
  criterion.meshChanged(s.nodes, s.triangles);
  s.nodes.x[2] = Vector(0.9, 0.05);  // flattens triangle (0, 1, 2): q = 0.17 from 0.87
  EXPECT_TRUE(criterion.needsRemesh(s.nodes, s.triangles));
  EXPECT_EQ(criterion.reason(), "distortion");
  criterion.meshChanged(s.nodes, s.triangles);
  s.nodes.x[2] = Vector(-0.5, -0.5);
  EXPECT_TRUE(criterion.needsRemesh(s.nodes, s.triangles));
  EXPECT_EQ(criterion.reason(), "inverted element");
}

TEST(RemeshCriterion, StepLimitAndEveryStep) {
  CaseState s = square(1.0);
  RemeshingControls controls;
  controls.maxStepsBetweenRemeshes = 3;
  RemeshCriterion criterion(controls);
  criterion.meshChanged(s.nodes, s.triangles);
  EXPECT_FALSE(criterion.needsRemesh(s.nodes, s.triangles));
  EXPECT_FALSE(criterion.needsRemesh(s.nodes, s.triangles));
  EXPECT_TRUE(criterion.needsRemesh(s.nodes, s.triangles));
  EXPECT_EQ(criterion.reason(), "step limit");
  controls.remeshEveryStep = true;
  RemeshCriterion always(controls);
  always.meshChanged(s.nodes, s.triangles);
  EXPECT_TRUE(always.needsRemesh(s.nodes, s.triangles));
}

TEST(RemeshCriterion, ApproachingParticleIsANewContactButAStandingGapIsNot) {
  CaseState s = square(1.0);
  // An isolated particle 2 h above the square.
  s.nodes.add(Vector(0.5, 3.0), Vector::Zero(), 1.0, 4, 0, -1, NodeFlag::isolated);
  RemeshingControls controls;
  controls.contactDistance = 0.8;
  RemeshCriterion criterion(controls);
  criterion.meshChanged(s.nodes, s.triangles);
  EXPECT_FALSE(criterion.needsRemesh(s.nodes, s.triangles));
  s.nodes.x[4] = Vector(0.0, 1.5);  // now 0.5 h from node 3, which it is not connected to
  EXPECT_TRUE(criterion.needsRemesh(s.nodes, s.triangles));
  EXPECT_EQ(criterion.reason(), "contact");
  // Remeshed with the particle still apart (the alpha shape kept it out): no trigger again.
  criterion.meshChanged(s.nodes, s.triangles);
  EXPECT_FALSE(criterion.needsRemesh(s.nodes, s.triangles));
}

TEST(RemeshCriterion, NodeCountChangeTriggers) {
  CaseState s = square(1.0);
  RemeshCriterion criterion{RemeshingControls{}};
  criterion.meshChanged(s.nodes, s.triangles);
  s.nodes.add(Vector(5, 5), Vector::Zero(), 1.0, 9, 0, -1, NodeFlag::isolated);
  EXPECT_TRUE(criterion.needsRemesh(s.nodes, s.triangles));
}

// A restart rebuilds the criterion from the folder (restore): it then decides as the one
// that saw the mesh being made and the steps since.
TEST(RemeshCriterion, RestoredCriterionDecidesLikeTheOriginal) {
  CaseState s = square(1.0);
  RemeshingControls controls;
  controls.maxStepsBetweenRemeshes = 4;
  RemeshCriterion original(controls);
  original.meshChanged(s.nodes, s.triangles);
  s.nodes.x[2] = Vector(1.05, 0.95);  // a little distortion
  ASSERT_FALSE(original.needsRemesh(s.nodes, s.triangles)) << original.reason();
  RemeshCriterion restored(controls);
  restored.restore(s.triangles, original.meshedPositions(), original.stepsSinceRemesh());
  EXPECT_EQ(restored.stepsSinceRemesh(), 1);
  for (const Vector& where : {Vector(1.1, 0.9), Vector(0.9, 0.05)}) {
    s.nodes.x[2] = where;
    const bool a = original.needsRemesh(s.nodes, s.triangles);
    const bool b = restored.needsRemesh(s.nodes, s.triangles);
    EXPECT_EQ(a, b);
    EXPECT_EQ(original.reason(), restored.reason());
  }
  EXPECT_TRUE(restored.needsRemesh(s.nodes, s.triangles));  // the flattened triangle
}
