#pragma once
// Equation numbers of the monolithic step system. The unknowns of a node, (u_x, u_y, p),
// sit together and nodes keep their order (the mesher's spatial order), which keeps the
// sparse matrix banded-ish and its 3x3 node blocks contiguous (doc/theory.md, "Cost of a
// step").
//
// Only nodes used by at least one triangle get unknowns. The values the constraints fix
// (fem/WallConditions.hpp: u = 0 on a noSlip wall node, p = 0 on a free-surface particle)
// are left out of the system (numbered -1); all of them are zero, so no lifting term is
// needed. A node of a slip wall (paper eq. 4) keeps its velocity unknowns rotated to the
// wall's (normal, tangent) frame (NodeConstraint::normal), with the normal one fixed: the
// constraint u.n = 0 is exact and the system stays square (doc/theory.md, "Boundary
// conditions"); toUnknowns() and fromUnknowns() convert a node's velocity.
#include <array>
#include <vector>

#include "core/CaseState.hpp"
#include "fem/P1Element.hpp"
#include "fem/WallConditions.hpp"

namespace pfem::fem {

class DofNumbering {
 public:
  DofNumbering() = default;
  // constraints: one per node (WallConditions::constraints).
  DofNumbering(const std::vector<NodeConstraint>& constraints,
               const std::vector<Triangle>& triangles);

  int size() const { return size_; }  // number of unknowns
  std::size_t nodeCount() const { return dofs_.size(); }
  std::size_t activeNodeCount() const { return activeNodes_; }
  bool isActive(std::size_t node) const { return active_[node] != 0; }
  // Equation number of a node's component (0..dim-1 velocity, dim pressure), -1 when the
  // value is constrained or the node has no unknowns.
  int dof(std::size_t node, int component) const { return dofs_[node][component]; }
  const std::array<int, dofsPerNode>& dofs(std::size_t node) const { return dofs_[node]; }

  // Whether some node's velocity unknowns are in a wall's frame.
  bool anyRotated() const { return !normals_.empty(); }
  // The wall normal of a rotated node (its frame is (n, t), t = (-n.y, n.x)); zero otherwise.
  Vector normal(std::size_t node) const {
    return normals_.empty() ? Vector::Zero() : normals_[node];
  }
  // A node's velocity in the frame of its unknowns ((u.n, u.t) for a rotated node, u itself
  // otherwise), and back.
  Vector toUnknowns(std::size_t node, const Vector& u) const {
    if (normals_.empty() || normals_[node] == Vector::Zero()) return u;
    const Vector& n = normals_[node];
    return Vector(n.dot(u), n.x() * u.y() - n.y() * u.x());
  }
  Vector fromUnknowns(std::size_t node, const Vector& v) const {
    if (normals_.empty() || normals_[node] == Vector::Zero()) return v;
    const Vector& n = normals_[node];
    return Vector(v[0] * n.x() - v[1] * n.y(), v[0] * n.y() + v[1] * n.x());
  }

 private:
  std::vector<std::array<int, dofsPerNode>> dofs_;
  std::vector<char> active_;
  std::vector<Vector> normals_;  // per node, when some node is rotated; else empty
  std::size_t activeNodes_ = 0;
  int size_ = 0;
};

}  // namespace pfem::fem
