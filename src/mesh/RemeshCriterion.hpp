#pragma once
// When to rebuild the mesh (doc/theory.md, "Remeshing"). Remeshing every step is what
// classic PFEM codes do and pay for; here the mesh is rebuilt only when
//   - an element has distorted: its shape quality q = 4 sqrt(3) A / (sum of squared edges)
//     (1 for an equilateral triangle) fell below qualityDrop times its value when the mesh
//     was made, or below minQuality, or it is inverted;
//   - a boundary or isolated particle came within contactDistance h of a node it is not
//     connected to and was farther from when the mesh was made (a new contact: free
//     surfaces meeting, a front reaching a dry wall; a pair the alpha shape left apart on
//     purpose does not trigger again and again);
//   - maxStepsBetweenRemeshes steps have passed, or remeshEveryStep is set.
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "mesh/RemeshingControls.hpp"

namespace pfem {

double shapeQuality(const Vector& a, const Vector& b, const Vector& c);

class RemeshCriterion {
 public:
  explicit RemeshCriterion(const RemeshingControls& controls) : controls_(controls) {}

  // Call right after a (re)mesh: records the element qualities and the mesh neighbours.
  void meshChanged(const Nodes& nodes, const std::vector<Triangle>& triangles);
  // The state meshChanged() and needsRemesh() left, for a restart: the mesh `triangles`
  // was made with the nodes at `meshedPositions`, stepsSinceRemesh steps ago.
  void restore(const std::vector<Triangle>& triangles, const std::vector<Vector>& meshedPositions,
               int stepsSinceRemesh);
  const std::vector<Vector>& meshedPositions() const { return meshedPositions_; }

  // Call after the particles moved: true if the next step needs a new mesh; reason()
  // then says why (for the log).
  bool needsRemesh(const Nodes& nodes, const std::vector<Triangle>& triangles);
  const std::string& reason() const { return reason_; }
  int stepsSinceRemesh() const { return steps_; }

 private:
  bool newContact(const Nodes& nodes) const;

  RemeshingControls controls_;
  std::vector<double> referenceQuality_;
  std::vector<Vector> meshedPositions_;           // positions when the mesh was made
  std::vector<int> neighbourStart_, neighbours_;  // meshNeighbours() of the mesh
  int steps_ = 0;
  std::string reason_;
};

}  // namespace pfem
