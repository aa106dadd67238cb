#include "mesh/RemeshCriterion.hpp"

#include <algorithm>
#include <cmath>

#include "core/PointGrid.hpp"

namespace pfem {

double shapeQuality(const Vector& a, const Vector& b, const Vector& c) {
  const Vector e1 = b - a, e2 = c - a, e3 = c - b;
  const double sumSquares = e1.squaredNorm() + e2.squaredNorm() + e3.squaredNorm();
  return sumSquares > 0 ? 4.0 * std::sqrt(3.0) * triangleArea(a, b, c) / sumSquares : 0.0;
}

void RemeshCriterion::meshChanged(const Nodes& nodes, const std::vector<Triangle>& triangles) {
  restore(triangles, nodes.x, 0);
}

void RemeshCriterion::restore(const std::vector<Triangle>& triangles,
                              const std::vector<Vector>& meshedPositions, int stepsSinceRemesh) {
  steps_ = stepsSinceRemesh;
  meshedPositions_ = meshedPositions;
  const std::vector<Vector>& x = meshedPositions_;
  referenceQuality_.resize(triangles.size());
  for (std::size_t e = 0; e < triangles.size(); ++e) {
    const Triangle& t = triangles[e];
    referenceQuality_[e] = shapeQuality(x[t[0]], x[t[1]], x[t[2]]);
  }
  // Adjacency: each node's neighbours through the triangles (itself included: the contact
  // test never asks for a node and itself).
  std::vector<int> incidentStart, incident;
  triangleIncidence(x.size(), triangles, incidentStart, incident);
  meshNeighbours(triangles, incidentStart, incident, neighbourStart_, neighbours_);
}

bool RemeshCriterion::needsRemesh(const Nodes& nodes, const std::vector<Triangle>& triangles) {
  ++steps_;
  reason_.clear();
  if (controls_.remeshEveryStep) return reason_ = "every step", true;
  if (steps_ >= controls_.maxStepsBetweenRemeshes) return reason_ = "step limit", true;
  if (neighbourStart_.size() != nodes.size() + 1) return reason_ = "nodes changed", true;
  for (std::size_t e = 0; e < triangles.size(); ++e) {
    const Triangle& t = triangles[e];
    const double q = shapeQuality(nodes.x[t[0]], nodes.x[t[1]], nodes.x[t[2]]);
    if (q <= 0) return reason_ = "inverted element", true;
    if (q < controls_.minQuality || q < controls_.qualityDrop * referenceQuality_[e])
      return reason_ = "distortion", true;
  }
  if (controls_.contactDistance > 0 && newContact(nodes)) return reason_ = "contact", true;
  return false;
}

bool RemeshCriterion::newContact(const Nodes& nodes) const {
  const std::size_t n = nodes.size();
  double hMax = 0;
  for (double h : nodes.h) hMax = std::max(hMax, h);
  PointGrid grid;
  grid.build(nodes.x, controls_.contactDistance * hMax);
  auto connected = [&](int i, int j) {
    auto first = neighbours_.begin() + neighbourStart_[i];
    auto last = neighbours_.begin() + neighbourStart_[i + 1];
    return std::binary_search(first, last, j);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t f = nodes.flags[i];
    const bool isolated = f & NodeFlag::isolated;
    if (!(f & NodeFlag::freeSurface) && !isolated) continue;
    const double reach = controls_.contactDistance * nodes.h[i];
    bool found = false;
    grid.forEachNear(nodes.x[i], reach, [&](int j) {
      if (found || j == int(i)) return;
      // Two isolated particles near each other are a spray, not a contact to mesh.
      if (isolated && (nodes.flags[j] & NodeFlag::isolated)) return;
      if ((nodes.x[j] - nodes.x[i]).squaredNorm() >= reach * reach) return;
      if ((meshedPositions_[j] - meshedPositions_[i]).squaredNorm() < reach * reach) return;
      if (!connected(int(i), j)) found = true;
    });
    if (found) return true;
  }
  return false;
}

}  // namespace pfem
