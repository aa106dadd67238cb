// P1/P1 element kernels on the reference triangle (0,0), (1,0), (0,1) against values
// computed by hand from fem/P1Element.hpp's formulas: A = 1/2, ∇N0 = (-1,-1), ∇N1 = (1,0),
// ∇N2 = (0,1). Coefficients rho = 2, eta = 3, dt = 1/2, tau = 1/10, b = (1/2, -4),
// u^n = (1,2), (3,4), (5,6). Entries are sums of a few exact binary fractions, so they are
// compared to 1e-14.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/P1Element.hpp"

namespace pfem::fem {
namespace {

constexpr int X = 0, Y = 1, P = pressureComponent;
constexpr double tol = 1e-14;

ElementPositions reference() { return {Vector(0, 0), Vector(1, 0), Vector(0, 1)}; }

ElementCoefficients coefficients(bool inertia = true) {
  ElementCoefficients c;
  c.density = 2.0;
  c.viscosity = 3.0;
  c.dt = 0.5;
  c.tau = 0.1;
  c.inertiaInStabilization = inertia;
  return c;
}

const ElementVelocities oldVelocity{Vector(1, 2), Vector(3, 4), Vector(5, 6)};
const Vector bodyForce(0.5, -4.0);
// A triangle with no symmetry, for the tests that compare one form of the kernels with another.
const ElementPositions generalTriangle{Vector(0.21, 0.13), Vector(1.43, 0.31), Vector(0.52, 0.97)};

double& at(ElementMatrix& K, int a, int i, int b, int j) {
  return K(localDof(a, i), localDof(b, j));
}

TEST(ElementGeometry, ReferenceTriangle) {
  ElementGeometry g;
  ASSERT_TRUE(computeGeometry(reference(), g));
  EXPECT_NEAR(g.measure, 0.5, tol);
  EXPECT_NEAR((g.gradients[0] - Vector(-1, -1)).norm(), 0.0, tol);
  EXPECT_NEAR((g.gradients[1] - Vector(1, 0)).norm(), 0.0, tol);
  EXPECT_NEAR((g.gradients[2] - Vector(0, 1)).norm(), 0.0, tol);
  EXPECT_NEAR(elementSize(g), 1.0, tol);  // sqrt(2A): the lattice spacing
}

TEST(ElementGeometry, ReproducesLinearFieldsOnAnyTriangle) {
  // Σ_a x_a ⊗ ∇N_a = I (linear fields are exact) and Σ_a ∇N_a = 0 (constants), on a
  // stretched, rotated, translated triangle; its area is the cross product's half.
  const ElementPositions x{Vector(1.3, -0.2), Vector(2.9, 0.4), Vector(1.7, 1.1)};
  ElementGeometry g;
  ASSERT_TRUE(computeGeometry(x, g));
  const Vector e1 = x[1] - x[0], e2 = x[2] - x[0];
  EXPECT_NEAR(g.measure, 0.5 * (e1.x() * e2.y() - e1.y() * e2.x()), 1e-15);
  Tensor identity = Tensor::Zero();
  Vector sum = Vector::Zero();
  for (int a = 0; a < 3; ++a) {
    identity += x[a] * g.gradients[a].transpose();
    sum += g.gradients[a];
  }
  EXPECT_NEAR((identity - Tensor::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(sum.norm(), 0.0, 1e-14);
}

TEST(ElementGeometry, RefusesInvertedAndDegenerateTriangles) {
  ElementGeometry g;
  EXPECT_FALSE(computeGeometry({Vector(0, 0), Vector(0, 1), Vector(1, 0)}, g));  // clockwise
  EXPECT_LT(g.measure, 0.0);
  EXPECT_FALSE(computeGeometry({Vector(0, 0), Vector(1, 1), Vector(2, 2)}, g));  // collinear
}

TEST(ElementKernels, LumpedMass) {
  ElementGeometry g;
  computeGeometry(reference(), g);
  ElementMatrix K = ElementMatrix::Zero();
  ElementVector f = ElementVector::Zero();
  addLumpedMass(g, coefficients(), oldVelocity, K, f);
  const double m = 2.0 * 0.5 / 3.0 / 0.5;  // rho A / 3 / dt = 2/3
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(at(K, a, i, a, i), m, tol);
      EXPECT_NEAR(f(localDof(a, i)), m * oldVelocity[a][i], tol);
    }
  EXPECT_NEAR(K.sum(), 6 * m, tol);  // diagonal only
  EXPECT_NEAR(f(localDof(0, P)), 0.0, tol);
}

TEST(ElementKernels, ViscousStiffnessHandValues) {
  ElementGeometry g;
  computeGeometry(reference(), g);
  ElementMatrix K = ElementMatrix::Zero();
  addViscous(g, coefficients(), K);
  // A eta = 3/2 times (δ_ij ∇N_a·∇N_b + ∂_i N_b ∂_j N_a).
  EXPECT_NEAR(at(K, 0, X, 0, X), 1.5 * (2 + 1), tol);
  EXPECT_NEAR(at(K, 0, Y, 0, Y), 1.5 * (2 + 1), tol);
  EXPECT_NEAR(at(K, 0, X, 0, Y), 1.5 * 1, tol);
  EXPECT_NEAR(at(K, 1, X, 1, X), 1.5 * (1 + 1), tol);
  EXPECT_NEAR(at(K, 1, Y, 1, Y), 1.5 * (1 + 0), tol);
  EXPECT_NEAR(at(K, 0, X, 1, X), 1.5 * (-1 - 1), tol);
  EXPECT_NEAR(at(K, 0, X, 1, Y), 1.5 * (1 * -1), tol);  // ∂_x N1 ∂_y N0
  EXPECT_NEAR(at(K, 0, Y, 1, X), 1.5 * (0 * -1), tol);  // ∂_y N1 ∂_x N0
  EXPECT_NEAR(at(K, 1, X, 2, Y), 1.5 * (0 * 0), tol);   // ∂_x N2 ∂_y N1
  EXPECT_NEAR(at(K, 2, X, 1, Y), 1.5 * (1 * 1), tol);   // ∂_x N1 ∂_y N2
  // No pressure entries.
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < dofsPerElement; ++r) {
      EXPECT_EQ(K(r, localDof(a, P)), 0.0);
      EXPECT_EQ(K(localDof(a, P), r), 0.0);
    }
}

TEST(ElementKernels, ViscousStiffnessIsSymmetricAndKillsRigidMotions) {
  const ElementPositions x{Vector(0.2, 0.1), Vector(1.4, 0.3), Vector(0.5, 0.9)};
  ElementGeometry g;
  computeGeometry(x, g);
  ElementMatrix K = ElementMatrix::Zero();
  addViscous(g, coefficients(), K);
  EXPECT_NEAR((K - K.transpose()).norm(), 0.0, 1e-13);
  ElementVector translation = ElementVector::Zero(), rotation = ElementVector::Zero(),
                stretch = ElementVector::Zero();
  for (int a = 0; a < 3; ++a) {
    translation(localDof(a, X)) = 0.7;
    translation(localDof(a, Y)) = -1.1;
    rotation(localDof(a, X)) = -x[a].y();  // u = ω × x
    rotation(localDof(a, Y)) = x[a].x();
    stretch(localDof(a, X)) = x[a].x();  // u = (x, -y): D = diag(1, -1)
    stretch(localDof(a, Y)) = -x[a].y();
  }
  EXPECT_NEAR((K * translation).norm(), 0.0, 1e-13);
  EXPECT_NEAR((K * rotation).norm(), 0.0, 1e-13);
  // Dissipation of a pure strain: ∫ 2 eta D:D = 2 eta A (1 + 1).
  EXPECT_NEAR(stretch.dot(K * stretch), 2 * 3.0 * g.measure * 2.0, 1e-12);
}

TEST(ElementKernels, PressureCouplingHandValues) {
  ElementGeometry g;
  computeGeometry(reference(), g);
  ElementMatrix K = ElementMatrix::Zero();
  addPressureCoupling(g, K);
  // -A/3 ∂_i N_a = -(1/6) ∂_i N_a, whatever b, and its transpose.
  for (int b = 0; b < 3; ++b) {
    EXPECT_NEAR(at(K, 0, X, b, P), 1.0 / 6, tol);
    EXPECT_NEAR(at(K, 0, Y, b, P), 1.0 / 6, tol);
    EXPECT_NEAR(at(K, 1, X, b, P), -1.0 / 6, tol);
    EXPECT_NEAR(at(K, 1, Y, b, P), 0.0, tol);
    EXPECT_NEAR(at(K, 2, X, b, P), 0.0, tol);
    EXPECT_NEAR(at(K, 2, Y, b, P), -1.0 / 6, tol);
  }
  EXPECT_NEAR((K - K.transpose()).norm(), 0.0, tol);
  // Divergence row of u = (x, y) (div u = 2): -∫ N_a div u = -2 A/3 = -1/3.
  ElementVector u = ElementVector::Zero();
  const ElementPositions x = reference();
  for (int a = 0; a < 3; ++a) {
    u(localDof(a, X)) = x[a].x();
    u(localDof(a, Y)) = x[a].y();
  }
  const ElementVector r = K * u;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(r(localDof(a, P)), -1.0 / 3, tol);
}

TEST(ElementKernels, PressureStabilizationHandValues) {
  ElementGeometry g;
  computeGeometry(reference(), g);
  for (bool inertia : {false, true}) {
    SCOPED_TRACE(inertia ? "with inertia" : "without inertia");
    ElementMatrix K = ElementMatrix::Zero();
    ElementVector f = ElementVector::Zero();
    addPressureStabilization(g, coefficients(inertia), bodyForce, oldVelocity, K, f);
    // Laplacian: -tau A ∇N_a·∇N_b = -(1/20) ∇N_a·∇N_b.
    EXPECT_NEAR(at(K, 0, P, 0, P), -0.1, tol);
    EXPECT_NEAR(at(K, 0, P, 1, P), 0.05, tol);
    EXPECT_NEAR(at(K, 1, P, 1, P), -0.05, tol);
    EXPECT_NEAR(at(K, 1, P, 2, P), 0.0, tol);
    // Gravity: -tau rho A ∇N_a·b = -(1/10) ∇N_a·b; inertia: -tau rho/dt A/3 ∇N_a·Σu^n
    // = -(1/15) ∇N_a·(9, 12).
    const double inertiaFactor = inertia ? -1.0 / 15 : 0.0;
    EXPECT_NEAR(f(localDof(0, P)), -0.1 * 3.5 + inertiaFactor * -21, tol);
    EXPECT_NEAR(f(localDof(1, P)), -0.1 * 0.5 + inertiaFactor * 9, tol);
    EXPECT_NEAR(f(localDof(2, P)), -0.1 * -4 + inertiaFactor * 12, tol);
    // Inertia couples the continuity row to the velocities: -(1/15) ∂_j N_a for every b.
    for (int b = 0; b < 3; ++b) {
      EXPECT_NEAR(at(K, 0, P, b, X), inertiaFactor * -1, tol);
      EXPECT_NEAR(at(K, 0, P, b, Y), inertiaFactor * -1, tol);
      EXPECT_NEAR(at(K, 1, P, b, X), inertiaFactor * 1, tol);
      EXPECT_NEAR(at(K, 2, P, b, Y), inertiaFactor * 1, tol);
    }
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) EXPECT_EQ(f(localDof(a, i)), 0.0);
  }
}

TEST(ElementKernels, BodyForceAndWholeSystem) {
  ElementGeometry g;
  computeGeometry(reference(), g);
  ElementMatrix K;
  ElementVector f;
  computeElementSystem(g, coefficients(), bodyForce, oldVelocity, K, f);
  // Momentum rhs: rho A/(3 dt) u^n + rho A/3 b = (2/3) u^n + (1/3) b.
  EXPECT_NEAR(f(localDof(0, X)), 2.0 / 3 * 1 + 0.5 / 3, tol);
  EXPECT_NEAR(f(localDof(0, Y)), 2.0 / 3 * 2 - 4.0 / 3, tol);
  EXPECT_NEAR(f(localDof(2, Y)), 2.0 / 3 * 6 - 4.0 / 3, tol);
  // K is the sum of the parts: mass + viscous at (0x,0x), coupling + inertia at (0p,1x).
  EXPECT_NEAR(at(K, 0, X, 0, X), 2.0 / 3 + 4.5, tol);
  EXPECT_NEAR(at(K, 0, P, 1, X), -1.0 / 6 + 1.0 / 15, tol);
  EXPECT_NEAR(at(K, 0, X, 1, P), 1.0 / 6, tol);

  // Hydrostatic state: u = u^n = 0 and p linear with ∇p = rho b solves K y = f exactly.
  const ElementVelocities rest{Vector::Zero(), Vector::Zero(), Vector::Zero()};
  computeElementSystem(g, coefficients(), bodyForce, rest, K, f);
  ElementVector y = ElementVector::Zero();
  const ElementPositions x = reference();
  for (int a = 0; a < 3; ++a) y(localDof(a, P)) = 2.0 * bodyForce.dot(x[a]) + 7.0;
  // Momentum rows of a single element are not in balance (the boundary traction ∮ p N_a n
  // is missing); the continuity rows are: the PSPG residual ∇p - rho b vanishes.
  const ElementVector r = K * y - f;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(r(localDof(a, P)), 0.0, tol);
}

TEST(ElementKernels, StabilizationTauLimits) {
  // Inertial limit dt/(2 rho), viscous limit h^2/(8 eta), harmonic combination between.
  EXPECT_NEAR(stabilizationTau(1.0, 1000.0, 0.0, 1e-3, 0.01), 1e-3 / 2000.0, 1e-20);
  EXPECT_NEAR(stabilizationTau(1.0, 1000.0, 1.0, 1e30, 0.01), 1e-4 / 8.0, 1e-18);
  EXPECT_NEAR(stabilizationTau(0.5, 1000.0, 1e-3, 1e-3, 0.01), 0.5 / (2e6 + 80.0), 1e-20);
}

TEST(ElementKernels, StrainAndShearRate) {
  const ElementPositions x{Vector(0.2, 0.1), Vector(1.4, 0.3), Vector(0.5, 0.9)};
  ElementGeometry g;
  computeGeometry(x, g);
  // Simple shear u = (gamma y, 0): D_xy = gamma/2, |gdot| = gamma.
  const double gamma = 3.7;
  ElementVelocities u;
  for (int a = 0; a < 3; ++a) u[a] = Vector(gamma * x[a].y() + 0.4, -0.2);
  const Tensor D = strainRate(g, u);
  EXPECT_NEAR(D(0, 0), 0.0, 1e-14);
  EXPECT_NEAR(D(1, 1), 0.0, 1e-14);
  EXPECT_NEAR(D(0, 1), gamma / 2, 1e-14);
  EXPECT_NEAR(D(1, 0), gamma / 2, 1e-14);
  EXPECT_NEAR(shearRate(D), gamma, 1e-13);
}

TEST(ElementKernels, OnePassSystemEqualsTheSumOfItsParts) {
  const ElementPositions& x = generalTriangle;
  ElementGeometry g;
  ASSERT_TRUE(computeGeometry(x, g));
  for (bool inertia : {false, true}) {
    const ElementCoefficients c = coefficients(inertia);
    ElementMatrix parts = ElementMatrix::Zero(), whole;
    ElementVector partsRhs = ElementVector::Zero(), wholeRhs;
    addLumpedMass(g, c, oldVelocity, parts, partsRhs);
    addViscous(g, c, parts);
    addPressureCoupling(g, parts);
    addPressureStabilization(g, c, bodyForce, oldVelocity, parts, partsRhs);
    addBodyForce(g, c, bodyForce, partsRhs);
    whole.setConstant(1e300);  // every entry must be written
    wholeRhs.setConstant(1e300);
    computeElementSystem(g, c, bodyForce, oldVelocity, whole, wholeRhs);
    EXPECT_LT((whole - parts).cwiseAbs().maxCoeff(), 1e-13 * parts.cwiseAbs().maxCoeff());
    EXPECT_LT((wholeRhs - partsRhs).cwiseAbs().maxCoeff(), 1e-13 * partsRhs.cwiseAbs().maxCoeff());
  }
}

TEST(ElementKernels, MatrixFreeResidualEqualsRhsMinusMatrixTimesValues) {
  const ElementPositions& x = generalTriangle;
  ElementGeometry g;
  ASSERT_TRUE(computeGeometry(x, g));
  ElementVector y;
  y << 0.3, -1.2, 5.0, 0.7, 0.4, -2.0, -0.9, 1.1, 3.5;
  for (bool inertia : {false, true}) {
    ElementCoefficients c = coefficients(inertia);
    c.dilation = 0.37;  // the volume correction's term goes through both
    ElementMatrix K;
    ElementVector f, r;
    computeElementSystem(g, c, bodyForce, oldVelocity, K, f);
    computeElementResidual(g, c, bodyForce, oldVelocity, y, r);
    const ElementVector expected = f - K * y;
    EXPECT_LT((r - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff());
  }
}

// The volume correction's dilation s turns the constraint into div u = s: a velocity field
// with that divergence (u = s x / 2) satisfies the continuity rows exactly, and without
// the dilation it leaves each row with ∫ N_a s = A s / 3.
TEST(ElementKernels, DilationMakesTheContinuityRowsAskForThatDivergence) {
  const ElementPositions& x = generalTriangle;
  ElementGeometry g;
  ASSERT_TRUE(computeGeometry(x, g));
  const double s = 0.8;
  ElementVelocities u;
  ElementVector y;
  for (int a = 0; a < nodesPerElement; ++a) {
    u[a] = 0.5 * s * x[a];
    y.segment<dim>(localDof(a, 0)) = u[a];
    y(localDof(a, pressureComponent)) = 0.0;
  }
  for (bool inertia : {false, true}) {
    ElementCoefficients c = coefficients(inertia);
    ElementVector r;
    c.dilation = s;
    // No body force and u^n = u: the stabilization's residual vanishes, so the rows hold
    // the divergence alone.
    computeElementResidual(g, c, Vector::Zero(), u, y, r);
    for (int a = 0; a < nodesPerElement; ++a)
      EXPECT_NEAR(r(localDof(a, pressureComponent)), 0.0, 1e-14) << "node " << a;
    c.dilation = 0.0;
    computeElementResidual(g, c, Vector::Zero(), u, y, r);
    for (int a = 0; a < nodesPerElement; ++a)
      EXPECT_NEAR(r(localDof(a, pressureComponent)), g.measure * s / 3, 1e-14) << "node " << a;
  }
}

}  // namespace
}  // namespace pfem::fem
