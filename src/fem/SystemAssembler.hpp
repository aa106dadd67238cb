#pragma once
// Assembly of the monolithic step system A y = f straight into a fixed sparse pattern.
//
// The connectivity is fixed between remeshes (doc/theory.md, "Cost of a step"), so buildPattern()
// runs once per mesh: it lays out the compressed column-major matrix (int indices, as the direct
// solvers expect) and records, for every element, the position in the value array of each of its
// dofsPerElement^2 local entries. assemble() then only zeroes the values and adds each element
// matrix through those positions: no triplets, no search, no allocation.
//
// Slip walls (doc/theory.md, "Boundary conditions"): the element system of a triangle with a
// rotated node (DofNumbering::normal) is turned to that node's (normal, tangent) frame,
// K <- Q^T K Q and f <- Q^T f, before it is scattered; the wall friction of each slip node
// (fem/WallConditions.hpp, WallFriction) adds its lumped Robin term length * c(u_t) to the
// diagonal of its tangential unknown; and on each wetted wall segment at a slip node the
// pressure's wall term is taken in the gradient form (WallEdge, symmetric in the momentum
// and continuity rows), so that the kink of a polygonal wall between two normals does not
// push the fluid along it. None costs anything in a scene without slip walls.
#include <Eigen/SparseCore>
#include <span>
#include <vector>

#include "fem/DofNumbering.hpp"

namespace pfem::fem {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct AssemblyParameters {
  double dt = 0.0;
  Vector bodyForce = Vector::Zero();  // b = g - a_ground(t)
  double tauFactor = 1.0;
  bool inertiaInStabilization = true;
  // x^n of all nodes: when given, the continuity rows take their divergence on the
  // midpoint configuration (setMidpointDivergence), which conserves each element's area.
  const std::vector<Vector>* startPositions = nullptr;
  // s_e of each element (ElementCoefficients::dilation); empty: 0 everywhere.
  std::span<const double> elementDilation = {};
  // The prestress of each element (addPrestress); empty: none (a scene without an elastic
  // phase).
  std::span<const Tensor> elementPrestress = {};
  // The viscosity's tangent in the matrix (addViscousTangent): each element's slope 4 eta'/s
  // and strain rate at the iterate; empty: none (a constant viscosity). assemble() only.
  std::span<const double> elementTangentSlope = {};
  std::span<const Tensor> elementStrainRate = {};
  // Per element, D_t : D(y) of the tangent's direction D_t = elementStrainRate and the
  // iterate's strain rate, where they differ (addViscousTangent); empty: D_t : D_t.
  std::span<const double> elementTangentProjection = {};
  // The viscosity that the PSPG parameter tau of each element takes (empty: the element's
  // viscosity). A state-dependent viscosity gives it from the start of the step, so that
  // the stabilization does not change from one iterate to the next.
  std::span<const double> elementStabilizationViscosity = {};
};

class SystemAssembler {
 public:
  // Pattern of the matrix for this numbering and mesh: every pair of unknowns of two nodes
  // that share a triangle (a node with itself included).
  // slip: what the slip walls add on this mesh (WallConditions::slipBoundary).
  void buildPattern(const DofNumbering& dofs, const std::vector<Triangle>& triangles,
                    const SlipBoundary& slip = {});

  // Assembles the matrix values and the right-hand side on the configuration `positions`
  // (all nodes, indexed like Nodes), with u^n = `oldVelocity` and one density and
  // viscosity per element. Returns -1, or the index of the first element whose area is not
  // positive there (inverted or degenerate: the configuration is not admissible).
  // iterate: the current unknowns, which the friction of a slip wall with a threshold
  // (tau0 > 0) is evaluated at (Picard: its secant coefficient); needed only then.
  long assemble(const std::vector<Vector>& positions, const std::vector<Vector>& oldVelocity,
                std::span<const double> elementDensity, std::span<const double> elementViscosity,
                const AssemblyParameters& parameters, const Eigen::VectorXd* iterate = nullptr);

  // r = f - A y on the configuration `positions`, element by element without forming A
  // (the same arguments as assemble()). Returns like assemble().
  long residual(const std::vector<Vector>& positions, const std::vector<Vector>& oldVelocity,
                std::span<const double> elementDensity, std::span<const double> elementViscosity,
                const AssemblyParameters& parameters, const Eigen::VectorXd& y, Eigen::VectorXd& r);

  const SparseMatrix& matrix() const { return matrix_; }
  Eigen::Map<const Eigen::VectorXd> rhs() const { return {rhs_.data(), rhs_.size() - 1}; }
  std::size_t elementCount() const { return elements_.size(); }
  const std::vector<Triangle>& elements() const { return elements_; }

 private:
  // One density and viscosity per element, and one dilation or none.
  bool onePerElement(std::span<const double> elementDensity,
                     std::span<const double> elementViscosity,
                     const AssemblyParameters& parameters) const;
  SparseMatrix matrix_;
  Eigen::VectorXd rhs_{1};  // one entry more: where every constrained local row goes
  Eigen::VectorXd values_;  // y with a trailing 0 (the value of every constrained entry)
  int trashSlot_ = 0;
  std::vector<Triangle> elements_;
  // Per element: value-array position of local entry (row r, column c) at r + c*dofsPerElement
  // (the element matrix's own column-major order); trashSlot_ when the row or column is
  // constrained.
  std::vector<std::array<int, dofsPerElement * dofsPerElement>> slots_;
  std::vector<std::array<int, dofsPerElement>> rows_;  // equation of each local row, or size
  // The elements with a rotated node, in element order, with each node's normal (zero: not
  // rotated); empty without slip walls.
  struct ElementFrame {
    std::size_t element;
    std::array<Vector, nodesPerElement> normal;
  };
  std::vector<ElementFrame> frames_;
  // The lumped wall friction: the tangential unknown, its diagonal slot, length and law.
  struct FrictionTerm {
    int dof;
    int slot;
    double length;
    SlipLaw law;
  };
  std::vector<FrictionTerm> friction_;
  // The pressure's wall term: a constant added at two slots (momentum row of a slip node's
  // tangential unknown, pressure column; and its transpose).
  struct WallPressureTerm {
    int velocityDof, pressureDof;
    int momentumSlot, continuitySlot;
    double value;
  };
  std::vector<WallPressureTerm> wallPressure_;
  bool frictionNeedsIterate_ = false;
};

}  // namespace pfem::fem
