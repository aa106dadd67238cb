#pragma once
// Equation numbers of the monolithic step system. The unknowns of a node, (u_x, u_y, p),
// sit together and nodes keep their order (the mesher's spatial order), which keeps the
// sparse matrix banded-ish and its 3x3 node blocks contiguous (doc/theory.md, "Cost of a
// step").
//
// Only nodes used by at least one triangle get unknowns. The values the constraints fix
// (fem/WallConditions.hpp: u = 0 on a noSlip wall node, p = 0 on a free-surface particle)
// are left out of the system (numbered -1); all of them are zero, so no lifting term is
// needed. A slip wall (paper eq. 4) will keep its nodes' velocity unknowns, rotated to the
// wall's (normal, tangent) frame (fem/WallNormals.hpp), with only the normal one fixed; the
// Robin traction is then a boundary-edge term of the assembler over that patch's segments.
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

 private:
  std::vector<std::array<int, dofsPerNode>> dofs_;
  std::vector<char> active_;
  std::size_t activeNodes_ = 0;
  int size_ = 0;
};

}  // namespace pfem::fem
