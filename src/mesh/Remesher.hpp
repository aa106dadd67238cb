#pragma once
// The remesh of the PFEM step (doc/theory.md, "Remeshing") and when it is due:
//   merge particles closer than minParticleDistance h (and drop those at walls), order the
//   nodes along a space-filling curve, triangulate (alpha shape), add a particle in the
//   middle of each edge longer than maxEdgeLength h and insert those into the same
//   triangulation; then the RemeshCriterion says, after each step, whether the next one
//   needs a new mesh.
// Its restart state (the mesh's node positions, steps since the remesh, the alpha the mesh
// was made with, whether a remesh was due) goes into the time folder, so that a run
// restarted from a folder meshes when the straight run did.
#include <cstddef>
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "mesh/AlphaShapeMesher.hpp"
#include "mesh/RemeshCriterion.hpp"
#include "mesh/RemeshingControls.hpp"

namespace pfem {

struct RemeshReport {
  std::size_t merged = 0;          // particle pairs merged into one
  std::size_t removedAtWalls = 0;  // particles removed next to a wall node
  std::size_t inserted = 0;        // particles added on long edges
  // Per material: the meshed area after the remesh minus before (what remeshing itself
  // adds or removes, apart from what the steps do).
  std::vector<double> volumeChange;
  double seconds = 0.0;
};

class Remesher {
 public:
  // up: the direction against gravity, or zero (see AlphaShapeMesher).
  explicit Remesher(const RemeshingControls& controls, const Vector& up = Vector::Zero());

  // Takes the mesh and the criterion's state from a time folder this solver wrote, when it
  // holds them, was meshed with the same alpha and no remesh was due; otherwise the first
  // step remeshes (reason "start"), as it does from blockPfemMesh's 0/.
  void restore(const CaseState& state);
  // Writes that state into `state` (meshedPositions and solverState) before it is written.
  void save(CaseState& state) const;

  // Whether the next step starts with a remesh, and why (for the log).
  bool due() const { return due_; }
  const std::string& reason() const { return reason_; }

  // Merge, triangulate, insert (see above). `volumes` (per material) hold the meshed areas
  // before and are set to those of the new mesh.
  RemeshReport remesh(CaseState& state, std::vector<double>& volumes);
  // How many meshes were made so far: changes whenever the connectivity does.
  long meshCount() const { return meshCount_; }

  // After the particles moved: decides whether the next step remeshes.
  void stepEnded(const CaseState& state);

 private:
  RemeshingControls controls_;
  AlphaShapeMesher mesher_;
  RemeshCriterion criterion_;
  bool due_ = true;
  std::string reason_ = "start";
  long meshCount_ = 0;
};

}  // namespace pfem
