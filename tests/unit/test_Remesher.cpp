// The remesh sequence (merge, triangulate, insert) and its restart state.
#include <gtest/gtest.h>

#include "core/InputError.hpp"
#include "mesh/MaterialAreas.hpp"
#include "mesh/ParticleSpacing.hpp"
#include "mesh/Remesher.hpp"
#include "solve/PfemSolutionControls.hpp"
#include "support/LatticeTank.hpp"

using namespace pfem;

namespace {
CaseState tank() {
  CaseState state = makeLatticeTank(LatticeTankOptions{});  // 4 x 4 particles
  state.nodes.materialNames = {"water"};
  return state;
}
}  // namespace

TEST(Remesher, RemeshesAtTheStartAndReportsTheVolumeItChanged) {
  CaseState state = tank();
  std::vector<double> volumes = materialAreas(state.nodes, state.triangles);
  const std::vector<double> before = volumes;
  Remesher remesher{RemeshingControls{}};
  EXPECT_TRUE(remesher.due());
  EXPECT_EQ(remesher.reason(), "start");
  const RemeshReport report = remesher.remesh(state, volumes);
  EXPECT_EQ(remesher.meshCount(), 1);
  EXPECT_FALSE(state.triangles.empty());
  // The volumes are those of the new mesh, and the report holds their change.
  const std::vector<double> meshed = materialAreas(state.nodes, state.triangles);
  ASSERT_EQ(report.volumeChange.size(), 1u);
  EXPECT_EQ(volumes, meshed);
  EXPECT_DOUBLE_EQ(report.volumeChange[0], meshed[0] - before[0]);
  // A lattice at rest has no pair closer than 0.1 h to merge and no edge longer than
  // 1.5 h to split (its diagonals are sqrt(2) h).
  EXPECT_EQ(report.merged, 0u);
  EXPECT_EQ(report.inserted, 0u);
  // Nothing moved: no remesh is due after a step.
  remesher.stepEnded(state);
  EXPECT_FALSE(remesher.due()) << remesher.reason();
}

TEST(Remesher, RestartStateRoundTrips) {
  CaseState state = tank();
  std::vector<double> volumes = materialAreas(state.nodes, state.triangles);
  RemeshingControls controls;
  controls.maxStepsBetweenRemeshes = 3;
  Remesher remesher(controls);
  remesher.remesh(state, volumes);
  remesher.stepEnded(state);  // one step since the remesh
  remesher.save(state);
  EXPECT_EQ(state.solverState.at("remeshPending"), 0);
  EXPECT_EQ(state.solverState.at("stepsSinceRemesh"), 1);
  EXPECT_EQ(state.solverState.at("meshAlpha"), controls.alpha);
  EXPECT_EQ(state.meshedPositions.size(), state.nodes.size());

  // A remesher restored from that state goes on as the first: due at the same step.
  Remesher restored(controls);
  restored.restore(state);
  EXPECT_FALSE(restored.due());
  for (int step = 2; step <= 3; ++step) {
    remesher.stepEnded(state);
    restored.stepEnded(state);
    EXPECT_EQ(restored.due(), remesher.due()) << "step " << step;
  }
  EXPECT_TRUE(restored.due());
  EXPECT_EQ(restored.reason(), "step limit");

  // Another alpha, or a remesh that was due, remeshes at the start.
  RemeshingControls otherAlpha = controls;
  otherAlpha.alpha = 1.4;
  Remesher changed(otherAlpha);
  changed.restore(state);
  EXPECT_TRUE(changed.due());
  state.solverState["remeshPending"] = 1;
  Remesher pending(controls);
  pending.restore(state);
  EXPECT_TRUE(pending.due());
  EXPECT_EQ(pending.reason(), "start");
}

TEST(RemeshingControls, AlphaIsReadWithTheRangeTheSolverAndTheMesherShare) {
  const auto read = [](const std::string& text) {
    return readAlpha(Dictionary::fromString(text, "pfemSolution"), "alpha", 1.3);
  };
  EXPECT_EQ(read(""), 1.3);
  EXPECT_EQ(read("alpha 1.2;"), 1.2);
  EXPECT_EQ(read("alpha 0.7072;"), 0.7072);  // just above 1/sqrt(2) = 0.70711
  EXPECT_THROW(read("alpha 0.7;"), InputError);
  EXPECT_THROW(read("alpha -1;"), InputError);
}

namespace {
// The index of the node at (x, y) in `state`, -1 if none.
int nodeAt(const CaseState& state, double x, double y) {
  for (std::size_t i = 0; i < state.nodes.size(); ++i)
    if ((state.nodes.x[i] - Vector(x, y)).norm() < 1e-9) return int(i);
  return -1;
}
}  // namespace

// Two interior particles 0.2 h apart are merged at a merge distance of 0.3 h, and a particle 0.2 h
// from a wall node stays: the removal beside a wall node has its own reach (0.1 h), below
// the wall clearance, so that the particles the motion holds off a wall survive; so has a
// pair with a free-surface particle, so that merging does not flatten the surface.
TEST(ParticleSpacing, MergesInteriorPairsFromAThirdOfHButTheBoundaryOnlyWithinATenth) {
  const double h = 0.1;
  CaseState state = tank();
  const int a = nodeAt(state, 2 * h, 2 * h), b = nodeAt(state, 3 * h, 2 * h);
  const int nearWall = nodeAt(state, h, h);  // the wall node (0, h) is h away
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  ASSERT_GE(nearWall, 0);
  state.nodes.x[b] = state.nodes.x[a] + Vector(0.2 * h, 0);
  state.nodes.x[nearWall] = Vector(0.2 * h, h);
  const std::size_t count = state.nodes.size();
  const double minDistance = 0.3;
  SpacingReport report = mergeCloseParticles(state, minDistance);
  EXPECT_EQ(report.merged, 1u);
  EXPECT_EQ(report.removedAtWalls, 0u);
  EXPECT_EQ(state.nodes.size(), count - 1);

  // Within 0.1 h of the wall node it goes.
  const int moved = nodeAt(state, 0.2 * h, h);
  ASSERT_GE(moved, 0);
  state.nodes.x[moved] = Vector(0.05 * h, h);
  report = mergeCloseParticles(state, minDistance);
  EXPECT_EQ(report.merged, 0u);
  EXPECT_EQ(report.removedAtWalls, 1u);
  EXPECT_EQ(state.nodes.size(), count - 2);

  // A pair with a free-surface particle is left alone at 0.2 h, merged within 0.1 h.
  const int top = nodeAt(state, 2 * h, 4 * h), below = nodeAt(state, 2 * h, 3 * h);
  ASSERT_GE(top, 0);
  ASSERT_GE(below, 0);
  ASSERT_TRUE(state.nodes.flags[top] & NodeFlag::freeSurface);
  state.nodes.x[below] = state.nodes.x[top] - Vector(0, 0.2 * h);
  report = mergeCloseParticles(state, minDistance);
  EXPECT_EQ(report.merged, 0u);
  const int lowered = nodeAt(state, 2 * h, 3.8 * h);
  ASSERT_GE(lowered, 0);
  state.nodes.x[lowered] = Vector(2 * h, 3.95 * h);
  report = mergeCloseParticles(state, minDistance);
  EXPECT_EQ(report.merged, 1u);
}

// The merge and split distances are read with the ranges that keep them meaningful: halves
// of a split edge must not be merged again, and no kept triangle has an edge of 2 alpha h.
TEST(RemeshingControls, SplitAndMergeDistancesAreCheckedAgainstEachOtherAndAlpha) {
  const auto read = [](const std::string& text) {
    return PfemSolutionControls::read(Dictionary::fromString(text, "pfemSolution")).remeshing;
  };
  const RemeshingControls defaults = read("");
  EXPECT_EQ(defaults.minParticleDistance, 0.1);
  EXPECT_EQ(defaults.maxEdgeLength, 1.5);
  EXPECT_EQ(read("remeshing { minParticleDistance 0.3; maxEdgeLength 1.8; }").maxEdgeLength, 1.8);
  EXPECT_EQ(read("remeshing { maxEdgeLength 0; }").maxEdgeLength, 0.0);  // never split
  // 1.5 is not above 1 + 2 * 0.3: the halves would be merged again.
  EXPECT_THROW(read("remeshing { minParticleDistance 0.3; }"), InputError);
  try {
    read("remeshing { alpha 0.72; }");  // the default 1.5 is past 2 alpha = 1.44
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("alpha"), std::string::npos) << what;
    EXPECT_NE(what.find("(the default)"), std::string::npos) << what;
  }
  EXPECT_THROW(read("remeshing { alpha 1.0; maxEdgeLength 2.1; }"), InputError);
}
