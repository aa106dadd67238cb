#include "fem/P1Element.hpp"

#include <cmath>

namespace pfem::fem {

static_assert(dim == 2, "computeGeometry and elementSize are written for triangles");

bool computeGeometry(const ElementPositions& x, ElementGeometry& geometry) {
  const Vector e1 = x[1] - x[0];
  const Vector e2 = x[2] - x[0];
  const double twiceArea = e1.x() * e2.y() - e1.y() * e2.x();
  geometry.measure = 0.5 * twiceArea;
  // Relative to the edge lengths, so that the test does not depend on units.
  if (!(twiceArea > 1e-14 * (e1.squaredNorm() + e2.squaredNorm()))) return false;
  const double inverse = 1.0 / twiceArea;
  // ∇N_1 = (e2_y, -e2_x)/2A, ∇N_2 = (-e1_y, e1_x)/2A, ∇N_0 = -(∇N_1 + ∇N_2).
  geometry.gradients[1] = Vector(e2.y(), -e2.x()) * inverse;
  geometry.gradients[2] = Vector(-e1.y(), e1.x()) * inverse;
  geometry.gradients[0] = -(geometry.gradients[1] + geometry.gradients[2]);
  const double share = -geometry.measure / nodesPerElement;
  for (int b = 0; b < nodesPerElement; ++b) geometry.divergence[b] = share * geometry.gradients[b];
  return true;
}

bool setMidpointDivergence(const ElementPositions& start, ElementGeometry& geometry) {
  ElementGeometry old;
  if (!computeGeometry(start, old)) return false;
  // -A ∇N_b/(dim+1) at the midpoint = mean of the values at both ends (linear in x).
  for (int b = 0; b < nodesPerElement; ++b)
    geometry.divergence[b] = 0.5 * (geometry.divergence[b] + old.divergence[b]);
  return true;
}

double elementSize(const ElementGeometry& geometry) { return std::sqrt(2.0 * geometry.measure); }

double stabilizationTau(double tauFactor, double density, double viscosity, double dt,
                        double size) {
  return tauFactor / (2.0 * density / dt + 8.0 * viscosity / (size * size));
}

namespace {
constexpr double nodeShare = 1.0 / nodesPerElement;  // ∫ N_a / A
}

void addLumpedMass(const ElementGeometry& g, const ElementCoefficients& c,
                   const ElementVelocities& oldVelocity, ElementMatrix& K, ElementVector& f) {
  const double m = c.density * g.measure * nodeShare / c.dt;
  for (int a = 0; a < nodesPerElement; ++a)
    for (int i = 0; i < dim; ++i) {
      K(localDof(a, i), localDof(a, i)) += m;
      f(localDof(a, i)) += m * oldVelocity[a][i];
    }
}

void addViscous(const ElementGeometry& g, const ElementCoefficients& c, ElementMatrix& K) {
  const double s = g.measure * c.viscosity;
  for (int b = 0; b < nodesPerElement; ++b)
    for (int a = 0; a < nodesPerElement; ++a) {
      const Vector& ga = g.gradients[a];
      const Vector& gb = g.gradients[b];
      const double laplace = s * ga.dot(gb);
      for (int j = 0; j < dim; ++j)
        for (int i = 0; i < dim; ++i)
          K(localDof(a, i), localDof(b, j)) += s * gb[i] * ga[j] + (i == j ? laplace : 0.0);
    }
}

void addPressureCoupling(const ElementGeometry& g, ElementMatrix& K) {
  const double s = -g.measure * nodeShare;
  for (int a = 0; a < nodesPerElement; ++a)
    for (int i = 0; i < dim; ++i) {
      const double v = s * g.gradients[a][i];
      for (int b = 0; b < nodesPerElement; ++b) {
        K(localDof(a, i), localDof(b, pressureComponent)) += v;  // -∫ p div w
        K(localDof(b, pressureComponent), localDof(a, i)) += v;  // -∫ q div u
      }
    }
}

void addPressureStabilization(const ElementGeometry& g, const ElementCoefficients& c,
                              const Vector& bodyForce, const ElementVelocities& oldVelocity,
                              ElementMatrix& K, ElementVector& f) {
  const double s = -c.tau * g.measure;
  for (int a = 0; a < nodesPerElement; ++a) {
    for (int b = 0; b < nodesPerElement; ++b)
      K(localDof(a, pressureComponent), localDof(b, pressureComponent)) +=
          s * g.gradients[a].dot(g.gradients[b]);
    f(localDof(a, pressureComponent)) += s * c.density * g.gradients[a].dot(bodyForce);
  }
  if (!c.inertiaInStabilization) return;
  const double si = s * c.density / c.dt * nodeShare;
  Vector oldSum = Vector::Zero();
  for (int b = 0; b < nodesPerElement; ++b) oldSum += oldVelocity[b];
  for (int a = 0; a < nodesPerElement; ++a) {
    for (int b = 0; b < nodesPerElement; ++b)
      for (int j = 0; j < dim; ++j)
        K(localDof(a, pressureComponent), localDof(b, j)) += si * g.gradients[a][j];
    f(localDof(a, pressureComponent)) += si * g.gradients[a].dot(oldSum);
  }
}

void addBodyForce(const ElementGeometry& g, const ElementCoefficients& c, const Vector& bodyForce,
                  ElementVector& f) {
  const double s = c.density * g.measure * nodeShare;
  for (int a = 0; a < nodesPerElement; ++a)
    for (int i = 0; i < dim; ++i) f(localDof(a, i)) += s * bodyForce[i];
}

void computeElementSystem(const ElementGeometry& g, const ElementCoefficients& c,
                          const Vector& bodyForce, const ElementVelocities& oldVelocity,
                          ElementMatrix& K, ElementVector& f) {
  // The five parts above in one pass that writes every entry once (the step assembles this
  // for every element at every nonlinear iteration; it is checked against the parts).
  const double A = g.measure;
  const double mass = c.density * A * nodeShare / c.dt;  // lumped, per node
  const double viscous = A * c.viscosity;
  const double coupling = -A * nodeShare;
  const double laplace = -c.tau * A;
  const double inertia = c.inertiaInStabilization ? laplace * c.density / c.dt * nodeShare : 0.0;
  const double force = c.density * A * nodeShare;
  Vector oldSum = Vector::Zero();
#pragma GCC unroll 4
  for (int b = 0; b < nodesPerElement; ++b) oldSum += oldVelocity[b];
#pragma GCC unroll 4
  for (int b = 0; b < nodesPerElement; ++b) {
    const Vector& gb = g.gradients[b];
#pragma GCC unroll 4
    for (int a = 0; a < nodesPerElement; ++a) {
      const Vector& ga = g.gradients[a];
      const double dot = ga.dot(gb);
      const double diagonal = viscous * dot + (a == b ? mass : 0.0);
#pragma GCC unroll 4
      for (int j = 0; j < dim; ++j) {
#pragma GCC unroll 4
        for (int i = 0; i < dim; ++i)
          K(localDof(a, i), localDof(b, j)) = viscous * gb[i] * ga[j] + (i == j ? diagonal : 0.0);
        K(localDof(a, pressureComponent), localDof(b, j)) = g.divergence[b][j] + inertia * ga[j];
      }
      for (int i = 0; i < dim; ++i)
        K(localDof(a, i), localDof(b, pressureComponent)) = coupling * ga[i];
      K(localDof(a, pressureComponent), localDof(b, pressureComponent)) = laplace * dot;
    }
    for (int i = 0; i < dim; ++i)
      f(localDof(b, i)) = mass * oldVelocity[b][i] + force * bodyForce[i];
    // -∫ N_b (div u - s_e): the dilation s_e goes to the right-hand side as coupling s_e.
    f(localDof(b, pressureComponent)) =
        laplace * c.density * gb.dot(bodyForce) + inertia * gb.dot(oldSum) + coupling * c.dilation;
  }
}

void computeElementResidual(const ElementGeometry& g, const ElementCoefficients& c,
                            const Vector& bodyForce, const ElementVelocities& oldVelocity,
                            const ElementVector& y, ElementVector& r) {
  const double A = g.measure;
  const double mass = c.density * A * nodeShare / c.dt;
  const double coupling = -A * nodeShare;
  const double laplace = -c.tau * A;
  const double inertia = c.inertiaInStabilization ? laplace * c.density / c.dt * nodeShare : 0.0;
  const double force = c.density * A * nodeShare;
  Tensor gradient = Tensor::Zero();  // ∂u_i/∂x_j
  Vector pressureGradient = Vector::Zero(), sum = Vector::Zero(), oldSum = Vector::Zero();
  double pressureSum = 0.0, divergenceRow = 0.0;
#pragma GCC unroll 4
  for (int b = 0; b < nodesPerElement; ++b) {
    const Vector u = y.segment<dim>(localDof(b, 0));
    const double p = y(localDof(b, pressureComponent));
    gradient += u * g.gradients[b].transpose();
    pressureGradient += p * g.gradients[b];
    pressureSum += p;
    sum += u;
    oldSum += oldVelocity[b];
    divergenceRow += g.divergence[b].dot(u);
  }
  const Tensor stress = (A * c.viscosity) * (gradient + gradient.transpose());  // 2 A eta D
  const Vector stabilization = laplace * (pressureGradient - c.density * bodyForce);
#pragma GCC unroll 4
  for (int a = 0; a < nodesPerElement; ++a) {
    const Vector& ga = g.gradients[a];
    const Vector u = y.segment<dim>(localDof(a, 0));
    // f - K y for the momentum rows: mass (u^n - u) + force b - 2 A eta D ∇N_a - coupling ∂N_a Σp.
    r.segment<dim>(localDof(a, 0)) = mass * (oldVelocity[a] - u) + force * bodyForce - stress * ga -
                                     (coupling * pressureSum) * ga;
    // Continuity: f_p - K y = -(coupling div u + laplace ∇N_a·(∇p - rho b) + inertia ∇N_a·(Σu -
    // Σu^n)).
    r(localDof(a, pressureComponent)) =
        coupling * c.dilation -
        (divergenceRow + ga.dot(stabilization) + inertia * ga.dot(sum - oldSum));
  }
}

Tensor velocityGradient(const ElementGeometry& g, const ElementVelocities& velocity) {
  Tensor gradient = Tensor::Zero();  // (grad u)_ij = ∂u_i/∂x_j
  for (int a = 0; a < nodesPerElement; ++a) gradient += velocity[a] * g.gradients[a].transpose();
  return gradient;
}

Tensor strainRate(const ElementGeometry& g, const ElementVelocities& velocity) {
  const Tensor gradient = velocityGradient(g, velocity);
  return 0.5 * (gradient + gradient.transpose());
}

void addPrestress(const ElementGeometry& g, const Tensor& prestress, ElementVector& f) {
  for (int a = 0; a < nodesPerElement; ++a) {
    const Vector force = g.measure * (prestress * g.gradients[a]);
    for (int i = 0; i < dim; ++i) f[localDof(a, i)] -= force[i];
  }
}

void addViscousTangent(const ElementGeometry& g, const Tensor& strainRate, double slope,
                       ElementMatrix& K, ElementVector& f) {
  addViscousTangent(g, strainRate, slope, strainRate.squaredNorm(), K, f);
}

void addViscousTangent(const ElementGeometry& g, const Tensor& strainRate, double slope,
                       double projection, ElementMatrix& K, ElementVector& f) {
  ElementVector b = ElementVector::Zero();  // b(ai) = D : D(N_a e_i) = (D ∇N_a)_i
  for (int a = 0; a < nodesPerElement; ++a) {
    const Vector d = strainRate * g.gradients[a];
    for (int i = 0; i < dim; ++i) b[localDof(a, i)] = d[i];
  }
  const double weight = g.measure * slope;
  K.noalias() += (weight * b) * b.transpose();
  f += (weight * projection) * b;
}

}  // namespace pfem::fem
