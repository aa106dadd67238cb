#include "mesh/Remesher.hpp"

#include "core/Stopwatch.hpp"
#include "mesh/MaterialAreas.hpp"
#include "mesh/ParticleSpacing.hpp"

namespace pfem {

namespace {
// The keys of the restart state in CaseState::solverState.
const std::string pendingKey = "remeshPending";
const std::string stepsKey = "stepsSinceRemesh";
const std::string alphaKey = "meshAlpha";
}  // namespace

Remesher::Remesher(const RemeshingControls& controls, const Vector& up)
    : controls_(controls), mesher_(controls.alpha, up), criterion_(controls) {}

void Remesher::restore(const CaseState& state) {
  const auto& saved = state.solverState;
  const auto pending = saved.find(pendingKey);
  const auto alpha = saved.find(alphaKey);
  const auto steps = saved.find(stepsKey);
  if (state.meshedPositions.empty() || pending == saved.end() || pending->second != 0 ||
      alpha == saved.end() || alpha->second != controls_.alpha || steps == saved.end())
    return;
  criterion_.restore(state.triangles, state.meshedPositions, static_cast<int>(steps->second));
  due_ = false;
}

void Remesher::save(CaseState& state) const {
  // The criterion's positions belong to the mesh only while no node was added or removed
  // since (particles leave the domain between remeshes).
  const bool meshCurrent = criterion_.meshedPositions().size() == state.nodes.size();
  state.meshedPositions = meshCurrent ? criterion_.meshedPositions() : std::vector<Vector>{};
  state.solverState[pendingKey] = due_ || !meshCurrent ? 1 : 0;
  state.solverState[stepsKey] = criterion_.stepsSinceRemesh();
  state.solverState[alphaKey] = controls_.alpha;
}

RemeshReport Remesher::remesh(CaseState& state, std::vector<double>& volumes) {
  Stopwatch clock;
  RemeshReport report;
  const std::vector<double> before = volumes;
  const SpacingReport spacing = mergeCloseParticles(state, controls_.minParticleDistance);
  report.merged = spacing.merged;
  report.removedAtWalls = spacing.removedAtWalls;
  reorderNodes(state, spatialOrder(state.nodes.x));
  mesher_.mesh(state.nodes, state.triangles);
  const std::size_t meshedNodes = state.nodes.size();
  if (const std::size_t added = insertParticlesOnLongEdges(state, controls_.maxEdgeLength)) {
    report.inserted = added;
    mesher_.addNodes(state.nodes, meshedNodes, state.triangles);
    reorderNodes(state, spatialOrder(state.nodes.x));  // the added nodes among the others
  }
  criterion_.meshChanged(state.nodes, state.triangles);
  volumes = materialAreas(state.nodes, state.triangles);
  report.volumeChange.resize(volumes.size());
  for (std::size_t m = 0; m < volumes.size(); ++m) report.volumeChange[m] = volumes[m] - before[m];
  ++meshCount_;
  report.seconds = clock.seconds();
  return report;
}

void Remesher::stepEnded(const CaseState& state) {
  due_ = criterion_.needsRemesh(state.nodes, state.triangles);
  reason_ = criterion_.reason();
}

}  // namespace pfem
