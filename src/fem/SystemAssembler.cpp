#include "fem/SystemAssembler.hpp"

#include <algorithm>
#include <stdexcept>

namespace pfem::fem {

namespace {

// K <- Q^T K Q and f <- Q^T f, Q block-diagonal with Q_a = [n t] for a rotated node a (its
// velocity unknowns are (u.n, u.t)) and the identity elsewhere.
void toNodeFrames(const std::array<Vector, nodesPerElement>& normal, ElementMatrix& K,
                  ElementVector& f) {
  for (int a = 0; a < nodesPerElement; ++a) {
    const Vector& n = normal[a];
    if (n == Vector::Zero()) continue;
    const int i0 = localDof(a, 0), i1 = localDof(a, 1);
    for (int c = 0; c < dofsPerElement; ++c) {
      const double x = K(i0, c), y = K(i1, c);
      K(i0, c) = n.x() * x + n.y() * y;
      K(i1, c) = -n.y() * x + n.x() * y;
    }
    for (int r = 0; r < dofsPerElement; ++r) {
      const double x = K(r, i0), y = K(r, i1);
      K(r, i0) = n.x() * x + n.y() * y;
      K(r, i1) = -n.y() * x + n.x() * y;
    }
    const double x = f[i0], y = f[i1];
    f[i0] = n.x() * x + n.y() * y;
    f[i1] = -n.y() * x + n.x() * y;
  }
}

// The element values y in Cartesian components (from the rotated nodes' frames), or the
// element residual rows into those frames (toFrames).
void convertVelocities(const std::array<Vector, nodesPerElement>& normal, ElementVector& v,
                       bool toFrames) {
  for (int a = 0; a < nodesPerElement; ++a) {
    const Vector& n = normal[a];
    if (n == Vector::Zero()) continue;
    const int i0 = localDof(a, 0), i1 = localDof(a, 1);
    const double x = v[i0], y = v[i1];
    if (toFrames) {
      v[i0] = n.x() * x + n.y() * y;
      v[i1] = -n.y() * x + n.x() * y;
    } else {
      v[i0] = n.x() * x - n.y() * y;
      v[i1] = n.y() * x + n.x() * y;
    }
  }
}

}  // namespace

void SystemAssembler::buildPattern(const DofNumbering& dofs, const std::vector<Triangle>& triangles,
                                   const SlipBoundary& slip) {
  const std::size_t nodeCount = dofs.nodeCount();
  elements_ = triangles;

  // The triangles of each node, and each node's neighbours (itself included), sorted.
  std::vector<int> incidentStart, incident, start, neighbours;
  triangleIncidence(nodeCount, triangles, incidentStart, incident);
  meshNeighbours(triangles, incidentStart, incident, start, neighbours);
  // Each node's free components: their rank among them (-1: constrained), and how many.
  std::vector<std::array<int, dofsPerNode>> rank(nodeCount);
  std::vector<int> freeCount(nodeCount, 0);
  for (std::size_t n = 0; n < nodeCount; ++n)
    for (int i = 0; i < dofsPerNode; ++i) rank[n][i] = dofs.dof(n, i) >= 0 ? freeCount[n]++ : -1;

  // rowsBefore[k], k in start[n] .. start[n+1]: rows that the neighbours of n before the
  // k-th put in a column of n.
  std::vector<int> rowsBefore(neighbours.size());
  std::vector<int> columnLength(nodeCount, 0);
  for (std::size_t n = 0; n < nodeCount; ++n) {
    int rows = 0;
    for (int k = start[n]; k < start[n + 1]; ++k) {
      rowsBefore[k] = rows;
      rows += freeCount[neighbours[k]];
    }
    columnLength[n] = rows;
  }

  // Columns follow the equation numbers: nodes in order, components in order.
  const int size = dofs.size();
  matrix_.resize(size, size);
  std::vector<int> outer(size + 1, 0);
  for (std::size_t n = 0; n < nodeCount; ++n)
    for (int j = 0; j < dofsPerNode; ++j)
      if (const int column = dofs.dof(n, j); column >= 0) outer[column + 1] = columnLength[n];
  for (int c = 0; c < size; ++c) outer[c + 1] += outer[c];
  // One value more than the pattern holds: the slot of every constrained entry, so that the
  // scatter in assemble() needs no branch. The outer indices end before it, so the matrix
  // (nonZeros(), products, the solvers) never sees it.
  matrix_.resizeNonZeros(outer[size] + 1);
  trashSlot_ = outer[size];
  std::copy(outer.begin(), outer.end(), matrix_.outerIndexPtr());
  int* inner = matrix_.innerIndexPtr();
  for (std::size_t n = 0; n < nodeCount; ++n)
    for (int j = 0; j < dofsPerNode; ++j) {
      const int column = dofs.dof(n, j);
      if (column < 0) continue;
      int position = outer[column];
      for (int k = start[n]; k < start[n + 1]; ++k) {
        const int neighbour = neighbours[k];
        for (int i = 0; i < dofsPerNode; ++i)
          if (const int row = dofs.dof(neighbour, i); row >= 0) inner[position++] = row;
      }
    }
  std::fill_n(matrix_.valuePtr(), matrix_.nonZeros() + 1, 0.0);
  rhs_.setZero(size + 1);  // the last entry takes the constrained rows

  // Element slots.
  slots_.resize(triangles.size());
  rows_.resize(triangles.size());
  for (std::size_t e = 0; e < triangles.size(); ++e) {
    const Triangle& t = triangles[e];
    for (int a = 0; a < nodesPerElement; ++a)
      for (int i = 0; i < dofsPerNode; ++i) {
        const int row = dofs.dof(t[a], i);
        rows_[e][localDof(a, i)] = row >= 0 ? row : size;
      }
  }
  // The slots, column node by column node: each neighbour's first row in the column node's
  // columns comes from a scattered array instead of a search of the neighbour list.
  std::vector<int> firstRow(nodeCount, 0);  // of a neighbour in the current column node
  for (std::size_t nb = 0; nb < nodeCount; ++nb) {
    for (int k = start[nb]; k < start[nb + 1]; ++k) firstRow[neighbours[k]] = rowsBefore[k];
    for (int q = incidentStart[nb]; q < incidentStart[nb + 1]; ++q) {
      const int e = incident[q];
      const Triangle& t = triangles[e];
      const int b = t[0] == int(nb) ? 0 : (t[1] == int(nb) ? 1 : 2);
      for (int j = 0; j < dofsPerNode; ++j) {
        const int column = dofs.dof(nb, j);
        for (int a = 0; a < nodesPerElement; ++a) {
          const int na = t[a];
          const int base = column >= 0 ? outer[column] + firstRow[na] : 0;
          for (int i = 0; i < dofsPerNode; ++i)
            slots_[e][localDof(a, i) + localDof(b, j) * dofsPerElement] =
                (column >= 0 && rank[na][i] >= 0) ? base + rank[na][i] : trashSlot_;
        }
      }
    }
  }

  // Slip walls: the frames of the elements' rotated nodes, and the friction's diagonals.
  frames_.clear();
  if (dofs.anyRotated())
    for (std::size_t e = 0; e < triangles.size(); ++e) {
      ElementFrame frame{e, {}};
      bool rotated = false;
      for (int a = 0; a < nodesPerElement; ++a) {
        frame.normal[a] = dofs.normal(triangles[e][a]);
        rotated = rotated || frame.normal[a] != Vector::Zero();
      }
      if (rotated) frames_.push_back(frame);
    }
  auto slotOf = [&](int row, int column) {
    for (int k = outer[column]; k < outer[column + 1]; ++k)
      if (inner[k] == row) return k;
    throw std::logic_error("SystemAssembler: no entry for a slip wall term in the pattern");
  };
  friction_.clear();
  frictionNeedsIterate_ = false;
  for (const WallFriction& wf : slip.friction) {
    const int dof = dofs.dof(wf.node, 1);
    if (dof < 0 || !(wf.length > 0)) continue;
    friction_.push_back({dof, slotOf(dof, dof), wf.length, wf.law});
    frictionNeedsIterate_ = frictionNeedsIterate_ || wf.law.dependsOnVelocity();
  }
  // -∫ p div w = ∫ ∇p·w - ∮ p w·n_out: on a wall segment the term ∮ p N_a (t_a·n_out) ds is
  // added back, with ∫ N_a N_b ds = L/3 (a = b) or L/6, n_out = -edge.normal.
  wallPressure_.clear();
  for (const WallEdge& edge : slip.edges)
    for (int a : {edge.a, edge.b}) {
      const Vector n = dofs.normal(a);
      const int velocity = dofs.dof(a, 1);
      if (n == Vector::Zero() || velocity < 0) continue;
      const double tn = Vector(-n.y(), n.x()).dot(edge.normal);
      for (int b : {edge.a, edge.b}) {
        const int pressure = dofs.dof(b, pressureComponent);
        if (pressure < 0) continue;
        const double value = -tn * edge.length * (a == b ? 1.0 / 3.0 : 1.0 / 6.0);
        wallPressure_.push_back(
            {velocity, pressure, slotOf(velocity, pressure), slotOf(pressure, velocity), value});
      }
    }
}

bool SystemAssembler::onePerElement(std::span<const double> elementDensity,
                                    std::span<const double> elementViscosity,
                                    const AssemblyParameters& parameters) const {
  const std::size_t n = elements_.size();
  return elementDensity.size() == n && elementViscosity.size() == n &&
         (parameters.elementDilation.empty() || parameters.elementDilation.size() == n) &&
         (parameters.elementPrestress.empty() || parameters.elementPrestress.size() == n) &&
         parameters.elementTangentSlope.size() == parameters.elementStrainRate.size() &&
         (parameters.elementTangentSlope.empty() || parameters.elementTangentSlope.size() == n) &&
         (parameters.elementTangentProjection.empty() ||
          parameters.elementTangentProjection.size() == parameters.elementTangentSlope.size());
}

namespace {
// What both assemble() and residual() need of element `t`: its geometry on `positions`
// (the divergence on the midpoint configuration when parameters.startPositions is given),
// its coefficients and its old velocities. False when the element is inverted or degenerate.
bool prepareElement(std::size_t e, const Triangle& t, const std::vector<Vector>& positions,
                    const std::vector<Vector>& oldVelocity, double density, double viscosity,
                    const AssemblyParameters& parameters, ElementGeometry& geometry,
                    ElementCoefficients& coefficients, ElementVelocities& uOld) {
  ElementPositions x;
  for (int a = 0; a < nodesPerElement; ++a) {
    x[a] = positions[t[a]];
    uOld[a] = oldVelocity[t[a]];
  }
  if (!computeGeometry(x, geometry)) return false;
  if (parameters.startPositions) {
    for (int a = 0; a < nodesPerElement; ++a) x[a] = (*parameters.startPositions)[t[a]];
    setMidpointDivergence(x, geometry);
  }
  coefficients.dilation = parameters.elementDilation.empty() ? 0.0 : parameters.elementDilation[e];
  coefficients.density = density;
  coefficients.viscosity = viscosity;
  coefficients.tau = stabilizationTau(parameters.tauFactor, density,
                                      parameters.elementStabilizationViscosity.empty()
                                          ? viscosity
                                          : parameters.elementStabilizationViscosity[e],
                                      parameters.dt, elementSize(geometry));
  return true;
}
}  // namespace

long SystemAssembler::assemble(const std::vector<Vector>& positions,
                               const std::vector<Vector>& oldVelocity,
                               std::span<const double> elementDensity,
                               std::span<const double> elementViscosity,
                               const AssemblyParameters& parameters,
                               const Eigen::VectorXd* iterate) {
  if (!onePerElement(elementDensity, elementViscosity, parameters))
    throw std::logic_error(
        "SystemAssembler::assemble: one density, viscosity (and dilation) per element");
  if (frictionNeedsIterate_ && !iterate)
    throw std::logic_error("SystemAssembler::assemble: slip friction with tau0 needs the iterate");
  double* values = matrix_.valuePtr();
  std::fill_n(values, matrix_.nonZeros() + 1, 0.0);
  rhs_.setZero();
  double* rhs = rhs_.data();

  ElementGeometry geometry;
  ElementCoefficients coefficients;
  coefficients.dt = parameters.dt;
  coefficients.inertiaInStabilization = parameters.inertiaInStabilization;
  ElementMatrix K;
  ElementVector f;
  ElementVelocities uOld;
  // The loop is compiled twice: without slip walls it is the loop it always was.
  const auto elements = [&]<bool withFrames>() -> long {
    auto frame = frames_.begin();
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      if (!prepareElement(e, elements_[e], positions, oldVelocity, elementDensity[e],
                          elementViscosity[e], parameters, geometry, coefficients, uOld))
        return static_cast<long>(e);
      computeElementSystem(geometry, coefficients, parameters.bodyForce, uOld, K, f);
      if (!parameters.elementPrestress.empty())
        addPrestress(geometry, parameters.elementPrestress[e], f);
      if (!parameters.elementTangentSlope.empty() && parameters.elementTangentSlope[e] != 0.0)
        addViscousTangent(geometry, parameters.elementStrainRate[e],
                          parameters.elementTangentSlope[e],
                          parameters.elementTangentProjection.empty()
                              ? parameters.elementStrainRate[e].squaredNorm()
                              : parameters.elementTangentProjection[e],
                          K, f);
      if constexpr (withFrames)
        if (frame != frames_.end() && frame->element == e) toNodeFrames((frame++)->normal, K, f);

      const int* slot = slots_[e].data();
      const double* k = K.data();
#pragma GCC unroll 81
      for (int s = 0; s < dofsPerElement * dofsPerElement; ++s) values[slot[s]] += k[s];
      const int* row = rows_[e].data();
      for (int r = 0; r < dofsPerElement; ++r) rhs[row[r]] += f[r];
    }
    return -1;
  };
  if (const long inverted = frames_.empty() ? elements.template operator()<false>()
                                            : elements.template operator()<true>();
      inverted >= 0)
    return inverted;
  for (const FrictionTerm& t : friction_)
    values[t.slot] += t.length * t.law.coefficient(iterate ? (*iterate)[t.dof] : 0.0);
  for (const WallPressureTerm& t : wallPressure_) {
    values[t.momentumSlot] += t.value;
    values[t.continuitySlot] += t.value;
  }
  values[trashSlot_] = 0.0;
  return -1;
}

long SystemAssembler::residual(const std::vector<Vector>& positions,
                               const std::vector<Vector>& oldVelocity,
                               std::span<const double> elementDensity,
                               std::span<const double> elementViscosity,
                               const AssemblyParameters& parameters, const Eigen::VectorXd& y,
                               Eigen::VectorXd& r) {
  const Eigen::Index size = rhs_.size() - 1;
  if (y.size() != size || !onePerElement(elementDensity, elementViscosity, parameters))
    throw std::logic_error("SystemAssembler::residual: sizes do not match the pattern");
  values_.resize(size + 1);
  values_.head(size) = y;
  values_[size] = 0.0;
  rhs_.setZero();  // accumulates r (its last entry takes the constrained rows)
  double* out = rhs_.data();

  ElementGeometry geometry;
  ElementCoefficients coefficients;
  coefficients.dt = parameters.dt;
  coefficients.inertiaInStabilization = parameters.inertiaInStabilization;
  ElementVector local, elementResidual;
  ElementVelocities uOld;
  const auto elements = [&]<bool withFrames>() -> long {
    auto frame = frames_.begin();
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      if (!prepareElement(e, elements_[e], positions, oldVelocity, elementDensity[e],
                          elementViscosity[e], parameters, geometry, coefficients, uOld))
        return static_cast<long>(e);
      const int* row = rows_[e].data();
      for (int k = 0; k < dofsPerElement; ++k) local[k] = values_[row[k]];
      bool rotated = false;
      if constexpr (withFrames) {
        rotated = frame != frames_.end() && frame->element == e;
        if (rotated) convertVelocities(frame->normal, local, false);
      }
      computeElementResidual(geometry, coefficients, parameters.bodyForce, uOld, local,
                             elementResidual);
      if (!parameters.elementPrestress.empty())
        addPrestress(geometry, parameters.elementPrestress[e], elementResidual);
      if constexpr (withFrames)
        if (rotated) convertVelocities((frame++)->normal, elementResidual, true);
      for (int k = 0; k < dofsPerElement; ++k) out[row[k]] += elementResidual[k];
    }
    return -1;
  };
  if (const long inverted = frames_.empty() ? elements.template operator()<false>()
                                            : elements.template operator()<true>();
      inverted >= 0)
    return inverted;
  for (const FrictionTerm& t : friction_)
    out[t.dof] -= t.length * t.law.coefficient(y[t.dof]) * y[t.dof];
  for (const WallPressureTerm& t : wallPressure_) {
    out[t.velocityDof] -= t.value * y[t.pressureDof];
    out[t.pressureDof] -= t.value * y[t.velocityDof];
  }
  r = rhs_.head(size);
  return -1;
}

}  // namespace pfem::fem
