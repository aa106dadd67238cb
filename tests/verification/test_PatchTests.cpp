// Patch tests of the P1/P1 PSPG step (doc/theory.md, "Stabilization") on fixed hand-made
// meshes (tests/support/LatticeTank.hpp; no CGAL):
//  1. a water column at rest in a tank, flat free surface: the exact hydrostatic pressure
//     p = rho g (H - y) and u = 0, on a regular and on a jittered mesh, with every linear
//     solver and both nonlinear solvers, for one and for several steps;
//  2. consistency on an irregular patch: linear velocity and pressure fields give the exact
//     discrete residual at interior nodes (zero for a divergence-free u with ∇p = rho b;
//     the pressure-gradient and divergence terms times the lumped area otherwise);
//  3. the assembled matrix is symmetric and quasi-definite without the PSPG inertia term,
//     and unsymmetric with it;
//  4. a free-falling blob accelerates at exactly g with zero pressure on an irregular mesh:
//     the PSPG residual ∇p - rho b + rho (u - u^n)/dt vanishes element by element.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "fem/SystemAssembler.hpp"
#include "solve/PfemStepSolver.hpp"
#include "support/LatticeTank.hpp"

namespace pfem {
namespace {

constexpr double rho = 1000.0, mu = 1e-3, g = 9.81;

TransportProperties water() { return TransportProperties::newtonian("water", rho, mu); }

// A full tank: particles touch both side walls; walls end at the free-surface height.
CaseState column(double jitter) {
  LatticeTankOptions o;
  o.columns = 8;
  o.rows = 10;
  o.spacing = 0.05;
  o.tankColumns = 9;
  o.wallRows = 10;
  o.jitter = jitter;
  o.seed = 7;
  return makeLatticeTank(o);
}

struct HydrostaticCase {
  LinearSolverType linear;
  NonlinearSolverType nonlinear;
  bool inertia;
  double jitter;
};

class Hydrostatic : public ::testing::TestWithParam<HydrostaticCase> {};

TEST_P(Hydrostatic, ExactPressureAndNoVelocity) {
  const HydrostaticCase c = GetParam();
  CaseState state = column(c.jitter);
  const double H = 10 * 0.05;
  StepSettings settings;
  settings.linearSolver = c.linear;
  settings.nonlinearSolver = c.nonlinear;
  settings.includeInertia = c.inertia;
  PfemStepSolver solver(settings, water());
  const Vector b(0.0, -g);
  const double dt = 2e-3;
  for (int step = 0; step < 5; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    const StepReport r = solver.solve(state.nodes, state.triangles, dt, b, step == 0);
    ASSERT_TRUE(r.converged) << r.failure;
    // From p = 0 the first iterate is already exact, so the second update is round-off.
    EXPECT_LE(r.iterations, 2);
    std::vector<bool> meshed(state.nodes.size(), false);
    for (const Triangle& t : state.triangles)
      for (int n : t) meshed[n] = true;
    double maxSpeed = 0.0, maxPressureError = 0.0, bedPressure = 0.0;
    for (std::size_t n = 0; n < state.nodes.size(); ++n) {
      maxSpeed = std::max(maxSpeed, state.nodes.u[n].norm());
      const double exact = rho * g * (H - state.nodes.x[n].y());
      if (meshed[n])  // nodes in no triangle carry no fluid (p = 0)
        maxPressureError = std::max(maxPressureError, std::abs(state.nodes.p[n] - exact));
      if (state.nodes.isWall(n) && state.nodes.x[n].y() == 0.0 && state.nodes.x[n].x() == 0.2)
        bedPressure = state.nodes.p[n];
    }
    // Round-off of a direct solve of ~300 unknowns whose entries span ~10 decades: the
    // errors seen are ~3e-14 of the bed pressure (4905 Pa) and ~5e-15 m/s.
    EXPECT_LT(maxSpeed, 1e-12);
    EXPECT_LT(maxPressureError, 1e-12 * rho * g * H);
    EXPECT_NEAR(bedPressure, rho * g * H, 1e-12 * rho * g * H);
    for (std::size_t n = 0; n < state.nodes.size(); ++n)  // the caller moves the particles
      state.nodes.x[n] += dt * state.nodes.u[n];
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllSolvers, Hydrostatic,
    ::testing::Values(
        HydrostaticCase{LinearSolverType::klu, NonlinearSolverType::anderson, true, 0.0},
        HydrostaticCase{LinearSolverType::umfpack, NonlinearSolverType::anderson, true, 0.0},
        HydrostaticCase{LinearSolverType::sparseLU, NonlinearSolverType::anderson, true, 0.0},
        HydrostaticCase{LinearSolverType::klu, NonlinearSolverType::fixedPoint, true, 0.2},
        HydrostaticCase{LinearSolverType::umfpack, NonlinearSolverType::anderson, false, 0.2},
        HydrostaticCase{LinearSolverType::sparseLU, NonlinearSolverType::fixedPoint, true, 0.2}));

// An irregular patch of particles, every value free (no flags), for operator tests.
struct Patch {
  Nodes nodes;
  std::vector<Triangle> triangles;
  std::vector<bool> interior;
};

Patch irregularPatch() {
  Patch patch;
  const int n = 6;
  const double h = 0.1;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> shift(-0.2 * h, 0.2 * h);
  patch.nodes.materialNames = {"water"};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inside = i > 0 && j > 0 && i < n && j < n;
      Vector x(i * h, j * h);
      if (inside) x += Vector(shift(random), shift(random));
      patch.nodes.add(x, Vector::Zero(), h, patch.nodes.size(), 0, -1, 0);
      patch.interior.push_back(inside);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if ((i + j) % 2) {
        patch.triangles.push_back({a, b, d});
        patch.triangles.push_back({b, c, d});
      } else {
        patch.triangles.push_back({a, b, c});
        patch.triangles.push_back({a, c, d});
      }
    }
  return patch;
}

// Residual A y - f of the assembled system for linear fields u = L x + u0, p = G·x + p0,
// with u^n = u (no acceleration).
Eigen::VectorXd patchResidual(const Patch& patch, const Tensor& L, const Vector& G, const Vector& b,
                              const fem::DofNumbering& dofs, std::vector<double>& lumpedArea) {
  fem::SystemAssembler assembler;
  assembler.buildPattern(dofs, patch.triangles);
  std::vector<Vector> velocity(patch.nodes.size());
  Eigen::VectorXd y(dofs.size());
  for (std::size_t n = 0; n < patch.nodes.size(); ++n) {
    const Vector& x = patch.nodes.x[n];
    velocity[n] = L * x + Vector(0.3, -0.7);
    for (int i = 0; i < dim; ++i) y[dofs.dof(n, i)] = velocity[n][i];
    y[dofs.dof(n, fem::pressureComponent)] = G.dot(x) + 123.0;
  }
  const std::vector<double> density(patch.triangles.size(), rho);
  const std::vector<double> viscosity(patch.triangles.size(), 0.5);  // a viscous fluid
  fem::AssemblyParameters parameters{1e-3, b, 1.0, true};
  EXPECT_EQ(assembler.assemble(patch.nodes.x, velocity, density, viscosity, parameters), -1);
  lumpedArea.assign(patch.nodes.size(), 0.0);
  fem::ElementGeometry geometry;
  for (const Triangle& t : patch.triangles) {
    fem::computeGeometry({patch.nodes.x[t[0]], patch.nodes.x[t[1]], patch.nodes.x[t[2]]}, geometry);
    for (int a : t) lumpedArea[a] += geometry.measure / 3;
  }
  return assembler.matrix() * y - assembler.rhs();
}

TEST(ConsistencyPatch, LinearFieldsInBalanceGiveZeroResidual) {
  const Patch patch = irregularPatch();
  const fem::DofNumbering dofs(fem::WallConditions().constraints(patch.nodes), patch.triangles);
  ASSERT_EQ(dofs.size(), 3 * static_cast<int>(patch.nodes.size()));
  Tensor L;
  L << 0.8, -1.3, 2.1, -0.8;  // trace 0: divergence-free, with rotation and shear
  const Vector G(350.0, -9810.0);
  std::vector<double> area;
  const Eigen::VectorXd r = patchResidual(patch, L, G, G / rho, dofs, area);
  for (std::size_t n = 0; n < patch.nodes.size(); ++n) {
    if (!patch.interior[n]) continue;
    // Scale: the pressure-gradient force on the node, |G| * area ~ 1e2 N/m.
    for (int i = 0; i < dim; ++i) {
      EXPECT_NEAR(r[dofs.dof(n, i)], 0.0, 1e-9) << "node " << n;
    }
    EXPECT_NEAR(r[dofs.dof(n, fem::pressureComponent)], 0.0, 1e-14) << "node " << n;
  }
}

TEST(ConsistencyPatch, PressureGradientAndDivergenceAreExact) {
  const Patch patch = irregularPatch();
  const fem::DofNumbering dofs(fem::WallConditions().constraints(patch.nodes), patch.triangles);
  Tensor L;
  L << 1.5, 0.4, -0.6, 0.5;  // div u = 2
  const Vector G(350.0, -9810.0);
  std::vector<double> area;
  // No body force: the momentum rows see the bare pressure gradient, ∫ ∇p N_a = G area_a
  // (the viscous rows of a constant strain rate vanish at interior nodes).
  const Eigen::VectorXd r = patchResidual(patch, L, G, Vector::Zero(), dofs, area);
  int checked = 0;
  for (std::size_t n = 0; n < patch.nodes.size(); ++n) {
    if (!patch.interior[n]) continue;
    for (int i = 0; i < dim; ++i) {
      EXPECT_NEAR(r[dofs.dof(n, i)], G[i] * area[n], 1e-9) << "node " << n;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 25);
  // With ∇p = rho b the continuity rows are -∫ N_a div u = -2 area_a.
  const Eigen::VectorXd r2 = patchResidual(patch, L, G, G / rho, dofs, area);
  for (std::size_t n = 0; n < patch.nodes.size(); ++n) {
    if (patch.interior[n]) {
      EXPECT_NEAR(r2[dofs.dof(n, fem::pressureComponent)], -2.0 * area[n], 1e-14);
    }
  }
}

TEST(SystemMatrix, SymmetricQuasiDefiniteWithoutInertiaTerm) {
  const CaseState state = column(0.2);
  const fem::DofNumbering dofs(fem::WallConditions().constraints(state.nodes), state.triangles);
  fem::SystemAssembler assembler;
  assembler.buildPattern(dofs, state.triangles);
  std::vector<Vector> velocity(state.nodes.size());
  for (std::size_t n = 0; n < velocity.size(); ++n)
    velocity[n] = state.nodes.isWall(n) ? Vector::Zero() : Vector(0.1, -0.2);
  const std::vector<double> density(state.triangles.size(), rho);
  const std::vector<double> viscosity(state.triangles.size(), mu);
  for (bool inertia : {false, true}) {
    SCOPED_TRACE(inertia ? "inertia" : "no inertia");
    fem::AssemblyParameters parameters{1e-3, Vector(0, -g), 1.0, inertia};
    ASSERT_EQ(assembler.assemble(state.nodes.x, velocity, density, viscosity, parameters), -1);
    const Eigen::MatrixXd A(assembler.matrix());
    const double asymmetry = (A - A.transpose()).norm() / A.norm();
    if (!inertia) {
      EXPECT_LT(asymmetry, 1e-15);
      // Velocity block positive definite, pressure block negative definite: an LDL^T
      // factorization exists for every symmetric ordering.
      std::vector<int> velocityDofs, pressureDofs;
      for (std::size_t n = 0; n < state.nodes.size(); ++n)
        for (int c = 0; c < fem::dofsPerNode; ++c)
          if (const int d = dofs.dof(n, c); d >= 0)
            (c == fem::pressureComponent ? pressureDofs : velocityDofs).push_back(d);
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(A(velocityDofs, velocityDofs)).info(), Eigen::Success);
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(-A(pressureDofs, pressureDofs)).info(), Eigen::Success);
    } else {
      EXPECT_GT(asymmetry, 1e-6);  // the -tau rho/dt ∫ ∇q·u coupling
    }
  }
}

TEST(SystemMatrix, MatrixFreeResidualEqualsAssembledOne) {
  const CaseState state = column(0.2);
  const fem::DofNumbering dofs(fem::WallConditions().constraints(state.nodes), state.triangles);
  fem::SystemAssembler assembler;
  assembler.buildPattern(dofs, state.triangles);
  std::vector<Vector> velocity(state.nodes.size());
  for (std::size_t n = 0; n < velocity.size(); ++n)
    velocity[n] = state.nodes.isWall(n) ? Vector::Zero() : Vector(0.1 * n, -0.2);
  const std::vector<double> density(state.triangles.size(), rho);
  const std::vector<double> viscosity(state.triangles.size(), 0.3);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::VectorXd y(dofs.size());
  for (Eigen::Index k = 0; k < y.size(); ++k) y[k] = value(random);
  for (bool inertia : {false, true}) {
    const fem::AssemblyParameters parameters{1e-3, Vector(0, -g), 1.0, inertia};
    ASSERT_EQ(assembler.assemble(state.nodes.x, velocity, density, viscosity, parameters), -1);
    const Eigen::VectorXd expected = assembler.rhs() - assembler.matrix() * y;
    Eigen::VectorXd r;
    ASSERT_EQ(assembler.residual(state.nodes.x, velocity, density, viscosity, parameters, y, r),
              -1);
    EXPECT_LT((r - expected).lpNorm<Eigen::Infinity>(), 1e-12 * expected.lpNorm<Eigen::Infinity>());
  }
}

CaseState freeBlob(const Vector& velocity) {
  // A square of particles, all boundary particles on the free surface, no walls; the
  // interior ones jittered so that the elements (and their tau) differ.
  CaseState state;
  Nodes& nodes = state.nodes;
  nodes.materialNames = {"water"};
  const int n = 8;
  const double h = 0.02;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> shift(-0.2 * h, 0.2 * h);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool boundary = i == 0 || j == 0 || i == n || j == n;
      const Vector jitter = boundary ? Vector::Zero() : Vector(shift(random), shift(random));
      nodes.add(Vector(i * h, j * h) + jitter, velocity, h, nodes.size(), 0, -1,
                boundary ? NodeFlag::freeSurface : std::uint8_t{0});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      state.triangles.push_back({a, b, c});
      state.triangles.push_back({a, c, d});
    }
  return state;
}

// With the inertia term the PSPG residual rho (u - u^n)/dt + grad p - rho b vanishes in free
// fall: no pressure, u = u0 + t b to round-off. Without it (the default) the residual is
// -rho b, whose rows cancel at every interior node except through the variation of tau
// between elements (its viscous part 8 eta/h^2 is 5e-5 of 2 rho/dt here, and the jitter
// moves h by 20%): a pressure of order (dtau/tau) rho g h ~ 2e-5 * 200 Pa = 4e-3 Pa, and a
// velocity error of order dt grad p / rho ~ 1e-6 m/s. The bounds leave a factor 4-5.
TEST(FreeFall, BlobAcceleratesAtGWithoutPressure) {
  const Vector b(0.0, -g);
  const Vector u0(0.4, 0.3);
  const double dt = 5e-3;
  for (bool inertia : {true, false}) {
    SCOPED_TRACE(inertia ? "includeInertia yes" : "includeInertia no");
    CaseState state = freeBlob(u0);
    StepSettings settings;
    settings.includeInertia = inertia;
    settings.linearSolver = inertia ? LinearSolverType::klu : LinearSolverType::ldlt;
    PfemStepSolver solver(settings, water());
    for (int step = 0; step < 3; ++step) {
      const Vector expected = u0 + (step + 1) * dt * b;
      const StepReport r = solver.solve(state.nodes, state.triangles, dt, b, step == 0);
      ASSERT_TRUE(r.converged) << r.failure;
      double maxVelocityError = 0.0, maxPressure = 0.0;
      for (std::size_t n = 0; n < state.nodes.size(); ++n) {
        maxVelocityError = std::max(maxVelocityError, (state.nodes.u[n] - expected).norm());
        maxPressure = std::max(maxPressure, std::abs(state.nodes.p[n]));
        state.nodes.x[n] += dt * state.nodes.u[n];
      }
      // |u| ~ 0.5 m/s, rho g L ~ 1.6e3 Pa.
      EXPECT_LT(maxVelocityError, inertia ? 1e-12 : 5e-6);
      EXPECT_LT(maxPressure, inertia ? 1e-9 : 1.6e-2);
    }
  }
}

}  // namespace
}  // namespace pfem
