// The remesh sequence (merge, triangulate, insert) and its restart state.
#include <gtest/gtest.h>

#include "core/InputError.hpp"
#include "mesh/MaterialAreas.hpp"
#include "mesh/Remesher.hpp"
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
