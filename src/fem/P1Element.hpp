#pragma once
// Equal-order P1/P1 simplex element of the monolithic Lagrangian step (doc/theory.md,
// "Discretization and weak form"), with PSPG pressure stabilization ("Stabilization"). Unknowns of
// an element node: the velocity components, then the pressure (local index node * dofsPerNode +
// component).
//
// Weak form on the configuration x^{n+1}, backward Euler, for test functions (w, q):
//   momentum:    ∫ rho (u - u^n)/dt · w + ∫ 2 eta D(u):D(w) - ∫ p div w = ∫ rho b · w
//   continuity: -∫ q div u - tau ∫ ∇q · (∇p - rho b + rho (u - u^n)/dt) = 0
// The mass is lumped (rho A / (dim+1) per node). The bracket of the PSPG term is the
// momentum residual of a P1 field (div(2 eta D) vanishes inside an element), so a fluid at
// rest with ∇p = rho b (linear p, which P1 represents) satisfies both equations exactly:
// this is what makes the hydrostatic state exact. The inertia part may be left out
// (includeInertia no); the matrix is then symmetric.
//
// Everything but the geometry is written for any `dim`; computeGeometry is the 2D part.
#include <Eigen/Core>
#include <array>

#include "core/Vector.hpp"

namespace pfem::fem {

inline constexpr int nodesPerElement = dim + 1;
inline constexpr int dofsPerNode = dim + 1;  // velocity components, then pressure
inline constexpr int pressureComponent = dim;
inline constexpr int dofsPerElement = nodesPerElement * dofsPerNode;

using ElementMatrix = Eigen::Matrix<double, dofsPerElement, dofsPerElement>;  // column-major
using ElementVector = Eigen::Matrix<double, dofsPerElement, 1>;
using ElementPositions = std::array<Vector, nodesPerElement>;
using ElementVelocities = std::array<Vector, nodesPerElement>;

constexpr int localDof(int node, int component) { return node * dofsPerNode + component; }

struct ElementGeometry {
  double measure = 0.0;                           // area in 2D (signed before the check)
  std::array<Vector, nodesPerElement> gradients;  // ∇N_a, constant on the element
  // The continuity rows -∫ q div u = Σ_b divergence[b]·u_b for every q = N_a: by default
  // -A/(dim+1) ∇N_b of this configuration (set by computeGeometry); setMidpointDivergence
  // takes them from the midpoint configuration instead.
  std::array<Vector, nodesPerElement> divergence;
};

// Area and shape-function gradients of a triangle. Returns false (and leaves the signed
// area in `geometry.measure`) when the triangle is degenerate or inverted (area <= 0
// with the nodes counter-clockwise): the configuration is then not admissible.
bool computeGeometry(const ElementPositions& x, ElementGeometry& geometry);

// Evaluates the divergence of the continuity rows on the midpoint configuration
// x^{n+1/2} = (x^n + x^{n+1})/2 instead of x^{n+1}. A triangle moving with a constant
// velocity gradient G over the step changes its area by A^n (dt tr G + dt^2 det G) =
// dt A^{n+1/2} div^{n+1/2} u exactly, while the divergence at n+1 leaves a -dt^2 det G A
// per step: a systematic volume gain in straining flow (det G < 0, a collapsing column),
// a loss in rotation. A ∇N_b is linear in the positions, so the midpoint weights are the
// mean of those at x^n and x^{n+1}. Returns false if the midpoint triangle is degenerate
// (then the weights of x^{n+1} stay).
bool setMidpointDivergence(const ElementPositions& start, ElementGeometry& geometry);

// Element size used by the stabilization: h = sqrt(2 A) in 2D. It equals the spacing of
// the square lattice the mesher starts from (a right triangle of legs h has A = h^2/2) and,
// unlike the longest edge, shrinks for a flat sliver, whose gradients are steep in its
// thin direction: the viscous limit tau ~ h^2/(8 eta) then stays consistent with them.
double elementSize(const ElementGeometry& geometry);

// tau = tauFactor / (2 rho/dt + 8 eta/h^2): the harmonic combination of the inertial
// (dt/(2 rho)) and viscous (h^2/(8 eta)) limits. With the inertia term in the PSPG residual,
// tau rho/dt <= tauFactor/2 must stay below 1, or the term -tau rho/dt ∫∇q·u cancels the
// divergence constraint -∫ q div u (by parts): StepSettings keeps tauFactor < 2.
double stabilizationTau(double tauFactor, double density, double viscosity, double dt, double size);

struct ElementCoefficients {
  double density = 0.0;    // rho_e
  double viscosity = 0.0;  // eta_e
  double dt = 0.0;
  double tau = 0.0;  // PSPG parameter of this element
  bool inertiaInStabilization = true;
  // s_e: the divergence the continuity rows ask for, div u = s_e instead of 0 (the volume
  // correction, solve/VolumeCorrection.hpp); 0 for the plain incompressible constraint.
  double dilation = 0.0;
};

// The parts of the element system, each added (+=) into K and f; they are separate so that
// the unit tests can check each against hand values.
// Lumped mass: K(ai, ai) += rho A / ((dim+1) dt); f(ai) += rho A / ((dim+1) dt) u^n_ai.
void addLumpedMass(const ElementGeometry& g, const ElementCoefficients& c,
                   const ElementVelocities& oldVelocity, ElementMatrix& K, ElementVector& f);
// Viscous: K(ai, bj) += A eta (δ_ij ∇N_a·∇N_b + ∂_i N_b ∂_j N_a)   (= ∫ 2 eta D(u):D(w)).
void addViscous(const ElementGeometry& g, const ElementCoefficients& c, ElementMatrix& K);
// Pressure gradient and divergence: K(ai, bp) += -A/(dim+1) ∂_i N_a, K(ap, bj) the same
// with a and b swapped (-∫ q div u); the pair is symmetric.
void addPressureCoupling(const ElementGeometry& g, ElementMatrix& K);
// PSPG: K(ap, bp) += -tau A ∇N_a·∇N_b; f(ap) += -tau rho A ∇N_a·b; with inertia also
// K(ap, bj) += -tau rho/dt A/(dim+1) ∂_j N_a and f(ap) += -tau rho/dt A/(dim+1) ∇N_a·Σ u^n_b.
void addPressureStabilization(const ElementGeometry& g, const ElementCoefficients& c,
                              const Vector& bodyForce, const ElementVelocities& oldVelocity,
                              ElementMatrix& K, ElementVector& f);
// Body force: f(ai) += rho A/(dim+1) b_i.
void addBodyForce(const ElementGeometry& g, const ElementCoefficients& c, const Vector& bodyForce,
                  ElementVector& f);

// The whole element system (K and f overwritten): the sum of the five parts above,
// computed in one pass.
void computeElementSystem(const ElementGeometry& g, const ElementCoefficients& c,
                          const Vector& bodyForce, const ElementVelocities& oldVelocity,
                          ElementMatrix& K, ElementVector& f);

// The element residual r = f - K y of computeElementSystem at the element values y, without
// forming K: the viscous rows are 2 A eta D(u) ∇N_a, the divergence -A/(dim+1) div u, the
// PSPG rows -tau A ∇N_a·∇p (+ inertia). For the chord iterations, which only need residuals.
void computeElementResidual(const ElementGeometry& g, const ElementCoefficients& c,
                            const Vector& bodyForce, const ElementVelocities& oldVelocity,
                            const ElementVector& y, ElementVector& r);

// Velocity gradient (grad u)_ij = ∂u_i/∂x_j of a P1 velocity field, constant on the element.
Tensor velocityGradient(const ElementGeometry& g, const ElementVelocities& velocity);
// Strain rate D = sym(grad u) of a P1 velocity field (its shear rate: pfem::shearRate).
Tensor strainRate(const ElementGeometry& g, const ElementVelocities& velocity);

// Prestress: a deviatoric stress tau_0 that does not depend on the unknowns (the elastic
// stress carried over from the last step, materials/BinghamMohrCoulomb.hpp) adds ∫ tau_0 : ∇w
// to the left of the momentum equation, so f(ai) -= A (tau_0 ∇N_a)_i.
void addPrestress(const ElementGeometry& g, const Tensor& prestress, ElementVector& f);

// The tangent of a shear-rate-dependent viscosity, for the matrix M of the step's
// fixed-point map (solve/PfemStepSolver.hpp) and not for its residual: with tau = 2 eta(s) D,
// s = |gdot| = sqrt(2 D:D), d tau = 2 eta dD + (4 eta'/s)(D:dD) D, so
//   K(ai, bj) += A slope b_ai b_bj,  b_ai = D : D(N_a e_i) = (D ∇N_a)_i,  slope = 4 eta'/s,
// with D the strain rate of the iterate y the element is assembled at. The map stays
// G(y) = y + M^-1 (f - A y) = M^-1 (f + T y) with T the added part, and T y = A slope (D:D) b:
//   f(ai) += A slope (D:D) b_ai.
// In simple shear this is the Newton linearization of tau(gdot): the tangent viscosity
// d tau / d gdot = eta + s eta' in D's own direction (mu + n tau_y exp(-n s) for the
// regularized Bingham law, positive), eta across it; so M stays positive definite.
void addViscousTangent(const ElementGeometry& g, const Tensor& strainRate, double slope,
                       ElementMatrix& K, ElementVector& f);
// The same with the right-hand side A slope projection b: projection = D_t : D(y) when the
// tangent's direction D_t is not the iterate's own strain rate (the law's strain rate, the
// element's less the volume correction's dilation), so that T y still cancels.
void addViscousTangent(const ElementGeometry& g, const Tensor& strainRate, double slope,
                       double projection, ElementMatrix& K, ElementVector& f);

}  // namespace pfem::fem
