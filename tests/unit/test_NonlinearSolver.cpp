// The nonlinear loop: the KINSOL fixed-point wrapper on small maps with a known fixed point,
// the PFEM step on moving configurations (convergence, independence of the fixed point
// from the iteration used, momentum balance, the failure contract, ballistic particles),
// and the checks of system/pfemSolution's step settings.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "core/InputError.hpp"
#include "fem/P1Element.hpp"
#include "io/Dictionary.hpp"
#include "materials/BinghamMohrCoulomb.hpp"
#include "materials/Newtonian.hpp"
#include "solve/FixedPointIteration.hpp"
#include "solve/PfemStepSolver.hpp"
#include "support/LatticeTank.hpp"

namespace pfem {
namespace {

// Unknowns of very different size (s_k from 1e-3 to 1e3), each with z = c_k cos z in its
// scaled value z = y_k / s_k; the plain iteration contracts by |c_k sin z*_k| <= 0.4.
constexpr int unknowns = 24;
double coefficient(int k) { return 0.3 + 0.4 * k / unknowns; }
double size(int k) { return std::pow(10.0, (k % 7) - 3); }

FixedPointIteration::Map cosineMap() {
  return [](const Eigen::VectorXd& y, Eigen::VectorXd& g) {
    g.resize(unknowns);
    for (int k = 0; k < unknowns; ++k) g[k] = size(k) * coefficient(k) * std::cos(y[k] / size(k));
    return true;
  };
}

double cosineFixedPoint(double c) {  // Newton on z - c cos z
  double z = 0.5;
  for (int i = 0; i < 50; ++i) z -= (z - c * std::cos(z)) / (1 + c * std::sin(z));
  return z;
}

Eigen::VectorXd cosineScale() {
  Eigen::VectorXd s(unknowns);
  for (int k = 0; k < unknowns; ++k) s[k] = 1.0 / size(k);
  return s;
}

TEST(FixedPointIteration, ConvergesOnScaledUnknownsAndAndersonIsFaster) {
  FixedPointIteration iteration;
  int iterations[2];
  for (int depth : {0, 3}) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(unknowns);
    const auto r = iteration.solve(y, cosineScale(), cosineMap(), depth, 1e-10, 100);
    ASSERT_TRUE(r.converged) << r.failure;
    EXPECT_LE(r.updateNorm, 1e-10);
    // An update below 1e-10 with contraction <= 0.4 leaves an error below 0.7e-10.
    for (int k = 0; k < unknowns; ++k)
      EXPECT_NEAR(y[k] / size(k), cosineFixedPoint(coefficient(k)), 1e-10) << k;
    iterations[depth > 0] = r.iterations;
  }
  EXPECT_GE(iterations[0], 20);  // 0.4^20 ~ 1e-8
  EXPECT_LT(iterations[1], iterations[0]);
}

TEST(FixedPointIteration, AndersonDepthIsCappedBelowTheSize) {
  // With more history than unknowns the least-squares problem is rank-deficient.
  FixedPointIteration iteration;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2);
  const FixedPointIteration::Map map = [](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
    g = (0.5 * v.array().cos()).matrix();
    return true;
  };
  const auto r = iteration.solve(y, Eigen::VectorXd::Ones(2), map, 5, 1e-12, 30);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_NEAR(y[0], cosineFixedPoint(0.5), 1e-11);
  EXPECT_LT(r.iterations, 20);
}

// On an affine map g(y) = M y + b, Anderson acceleration of depth m is GMRES in disguise
// (Walker & Ni, SIAM J. Numer. Anal. 49, 2011): when the part of M that does not vanish has
// rank <= m, it reaches the fixed point in about rank + 2 iterations, where the plain
// iteration, contracting by 0.9 per step, needs over 250 for 1e-12. This exercises the
// vector kernels KINSOL runs on (dot products, linear sums and combinations).
TEST(FixedPointIteration, AndersonSolvesAnAffineMapOfLowRankInAFewSteps) {
  constexpr int n = 5;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  M(0, 3) = 0.9;  // a rotation by 90 degrees, scaled by 0.9, of unknowns 0 and 3
  M(3, 0) = -0.9;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  const Eigen::VectorXd fixedPoint = (Eigen::MatrixXd::Identity(n, n) - M).lu().solve(b);
  const FixedPointIteration::Map map = [&](const Eigen::VectorXd& y, Eigen::VectorXd& g) {
    g = M * y + b;
    return true;
  };
  FixedPointIteration iteration;
  for (int depth : {0, 3}) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
    const auto r = iteration.solve(y, Eigen::VectorXd::Ones(n), map, depth, 1e-12, 400);
    ASSERT_TRUE(r.converged) << r.failure;
    EXPECT_LT((y - fixedPoint).lpNorm<Eigen::Infinity>(), 1e-10) << "depth " << depth;
    if (depth == 0)
      EXPECT_GT(r.iterations, 250);
    else
      EXPECT_LE(r.iterations, 5);
  }
}

TEST(FixedPointIteration, ReportsMapFailuresDivergenceAndExceptions) {
  FixedPointIteration iteration;
  const Eigen::VectorXd scale = Eigen::VectorXd::Ones(3);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(3);
  std::string why;
  int calls = 0;
  const FixedPointIteration::Map failing = [&](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
    g = v;
    if (++calls == 2) {
      why = "cannot evaluate here";
      return false;
    }
    g.array() += 1.0;
    return true;
  };
  auto r = iteration.solve(y, scale, failing, 3, 1e-8, 20, &why);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.failure, "cannot evaluate here");

  const FixedPointIteration::Map diverging = [](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
    g = 2.0 * v;
    g.array() += 1.0;
    return true;
  };
  y.setZero();
  r = iteration.solve(y, scale, diverging, 0, 1e-8, 7);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_NE(r.failure.find("no convergence in 7 iterations"), std::string::npos) << r.failure;

  const FixedPointIteration::Map throwing = [](const Eigen::VectorXd&, Eigen::VectorXd&) -> bool {
    throw std::runtime_error("from the map");
  };
  EXPECT_THROW(iteration.solve(y, scale, throwing, 3, 1e-8, 5), std::runtime_error);
  // Still usable afterwards, with another size.
  Eigen::VectorXd z = Eigen::VectorXd::Zero(unknowns);
  r = iteration.solve(z, cosineScale(), cosineMap(), 3, 1e-10, 50);
  EXPECT_TRUE(r.converged);
}

TransportProperties water() { return TransportProperties::newtonian("water", 1000.0, 1e-3); }

// Adds a BinghamMohrCoulomb material named `name` to `t`.
void addBinghamMohrCoulomb(TransportProperties& t, const std::string& name,
                           const BinghamMohrCoulomb::Parameters& parameters) {
  t.materials.push_back(
      {name, std::make_shared<BinghamMohrCoulomb>(name, parameters), std::nullopt});
}

constexpr double a = 0.05715, g = 9.81;

// A lattice tank of dry sand: granularImpact's law (rho 1379, mu 1, phi 35, c 0, n = 10 s).
struct SandTank {
  CaseState state;
  TransportProperties transport;
};
SandTank sandTank(int columns, int rows, double spacing, int tankColumns, int wallRows) {
  LatticeTankOptions o;
  o.columns = columns;
  o.rows = rows;
  o.spacing = spacing;
  o.tankColumns = tankColumns;
  o.wallRows = wallRows;
  SandTank tank{makeLatticeTank(o), {}};
  tank.state.nodes.materialNames = {"sand"};
  addBinghamMohrCoulomb(tank.transport, "sand",
                        {.density = 1379,
                         .viscosity = 1,
                         .frictionAngleDegrees = 35,
                         .cohesion = 0,
                         .regularization = 10,
                         .shearModulus = std::nullopt});
  return tank;
}

CaseState damBreakColumn() {
  LatticeTankOptions o;
  o.columns = 8;
  o.rows = 16;
  o.spacing = a / 8;
  o.tankColumns = 40;
  o.wallRows = 20;
  o.jitter = 0.1;
  return makeLatticeTank(o);
}

void move(Nodes& nodes, double dt) {
  for (std::size_t n = 0; n < nodes.size(); ++n) nodes.x[n] += dt * nodes.u[n];
}

TEST(PfemStepSolver, DamBreakStepsConvergeInFewIterations) {
  // dt at Courant 0.5 of the collapse velocity sqrt(2 g a); 15 steps (t = 0.025 s) of the
  // collapse on the initial mesh (the caller would remesh; a corner element inverts at 18).
  const double dt = 0.5 * (a / 8) / std::sqrt(2 * g * a);
  for (Refactorization refactorize : {Refactorization::everyIteration, Refactorization::whenSlow}) {
    SCOPED_TRACE(refactorize == Refactorization::whenSlow ? "whenSlow" : "everyIteration");
    CaseState state = damBreakColumn();
    StepSettings settings;
    settings.refactorize = refactorize;
    PfemStepSolver solver(settings, water());
    int total = 0, factorizations = 0;
    for (int step = 0; step < 15; ++step) {
      const StepReport r = solver.solve(state.nodes, state.triangles, dt, Vector(0, -g), step == 0);
      ASSERT_TRUE(r.converged) << "step " << step << ": " << r.failure;
      EXPECT_LE(r.residual, settings.tolerance);
      // Picard converges by a factor ~0.02-0.06 per iteration at this Courant number
      // (geometry only): 2-5 iterations; the chord with an older factorization needs more.
      EXPECT_LE(r.iterations, refactorize == Refactorization::whenSlow ? 8 : 5) << step;
      total += r.iterations;
      factorizations += r.factorizations;
      move(state.nodes, dt);
    }
    if (refactorize == Refactorization::whenSlow) {
      EXPECT_LT(factorizations, 15);  // it does keep factorizations across steps
    } else {
      EXPECT_EQ(factorizations, total);
    }
  }
}

TEST(PfemStepSolver, TheFixedPointDoesNotDependOnTheIteration) {
  // Advance a few steps so that the column moves, then take the same step three ways.
  CaseState state = damBreakColumn();
  const double dt = 0.5 * (a / 8) / std::sqrt(2 * g * a);
  {
    PfemStepSolver warmUp(StepSettings{}, water());
    for (int step = 0; step < 8; ++step) {
      ASSERT_TRUE(
          warmUp.solve(state.nodes, state.triangles, dt, Vector(0, -g), step == 0).converged);
      move(state.nodes, dt);
    }
  }
  std::vector<Nodes> results;
  for (int variant = 0; variant < 3; ++variant) {
    StepSettings settings;
    settings.tolerance = 1e-10;
    settings.nonlinearSolver =
        variant == 1 ? NonlinearSolverType::fixedPoint : NonlinearSolverType::anderson;
    settings.refactorize =
        variant == 2 ? Refactorization::everyIteration : Refactorization::whenSlow;
    settings.linearSolver = variant == 2 ? LinearSolverType::umfpack : LinearSolverType::ldlt;
    PfemStepSolver solver(settings, water());
    Nodes nodes = state.nodes;
    const StepReport r = solver.solve(nodes, state.triangles, dt, Vector(0, -g), true);
    ASSERT_TRUE(r.converged) << r.failure;
    results.push_back(nodes);
  }
  // The scaled update is below 1e-10; with contraction < 0.1 the distance to the fixed
  // point is about as small: 1e-9 of Uref (~0.75 m/s) and of pref (~1.1e3 Pa) is ample.
  for (int variant = 1; variant < 3; ++variant)
    for (std::size_t n = 0; n < state.nodes.size(); ++n) {
      EXPECT_LT((results[variant].u[n] - results[0].u[n]).norm(), 1e-9);
      EXPECT_NEAR(results[variant].p[n], results[0].p[n], 1e-6);
    }
}

TEST(PfemStepSolver, FreeBlobKeepsItsMomentumBalance) {
  // A blob in flight (no walls), spinning and shearing: the momentum equations summed over
  // the nodes leave Σ m_a (u_a - u^n_a) = dt Σ m_a b (the viscous and pressure forces
  // are internal), with the lumped masses m_a of the configuration x^n + dt u^{n+1}.
  LatticeTankOptions o;  // borrow the lattice, then drop the walls
  o.columns = 8;
  o.rows = 8;
  o.spacing = 0.01;
  o.tankColumns = 9;
  o.wallRows = 8;
  o.jitter = 0.15;
  CaseState tank = makeLatticeTank(o);
  CaseState blob;
  std::vector<int> index(tank.nodes.size(), -1);
  for (std::size_t n = 0; n < tank.nodes.size(); ++n) {
    if (tank.nodes.isWall(n)) continue;
    const Vector x = tank.nodes.x[n];
    const Vector u(-8.0 * (x.y() - 0.045) + 0.1, 8.0 * (x.x() - 0.045) + 0.3 * x.x());
    index[n] = static_cast<int>(blob.nodes.add(x, u, o.spacing, blob.nodes.size(), 0, -1, 0));
  }
  for (const Triangle& t : tank.triangles)
    if (index[t[0]] >= 0 && index[t[1]] >= 0 && index[t[2]] >= 0)
      blob.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  blob.nodes.materialNames = {"water"};
  // Free surface: nodes on the blob's outer lattice lines.
  for (std::size_t n = 0; n < blob.nodes.size(); ++n) {
    const Vector x = blob.nodes.x[n] / o.spacing;
    if (std::abs(x.x() - 1) < 0.3 || std::abs(x.x() - 8) < 0.3 || std::abs(x.y() - 1) < 0.3 ||
        std::abs(x.y() - 8) < 0.3)
      blob.nodes.flags[n] = NodeFlag::freeSurface;
  }
  StepSettings settings;
  settings.tolerance = 1e-12;
  PfemStepSolver solver(settings, water());
  const Vector b(0.0, -g);
  const double dt = 2e-3;
  const Nodes before = blob.nodes;
  const StepReport r = solver.solve(blob.nodes, blob.triangles, dt, b, true);
  ASSERT_TRUE(r.converged) << r.failure;
  std::vector<double> mass(blob.nodes.size(), 0.0);
  fem::ElementGeometry geometry;
  for (const Triangle& t : blob.triangles) {
    fem::ElementPositions x;
    for (int k = 0; k < 3; ++k) x[k] = before.x[t[k]] + dt * blob.nodes.u[t[k]];
    ASSERT_TRUE(fem::computeGeometry(x, geometry));
    for (int k : t) mass[k] += 1000.0 * geometry.measure / 3;
  }
  Vector change = Vector::Zero(), expected = Vector::Zero();
  double totalMass = 0.0;
  for (std::size_t n = 0; n < blob.nodes.size(); ++n) {
    change += mass[n] * (blob.nodes.u[n] - before.u[n]);
    expected += dt * mass[n] * b;
    totalMass += mass[n];
  }
  // Against the momentum change of the gravity alone, 2e-3 * 9.81 * M: the spin makes
  // changes of u of ~0.1 m/s per node that must cancel in the sum.
  EXPECT_LT((change - expected).norm(), 1e-9 * totalMass);
  EXPECT_GT(r.iterations, 1);
}

TEST(PfemStepSolver, FailureLeavesTheNodesUnchanged) {
  CaseState state = damBreakColumn();
  // A velocity field that squashes the column into the bed within the step.
  for (std::size_t n = 0; n < state.nodes.size(); ++n)
    if (!state.nodes.isWall(n)) state.nodes.u[n] = Vector(0.0, -50.0 * state.nodes.x[n].y());
  const Nodes before = state.nodes;
  PfemStepSolver solver(StepSettings{}, water());
  const StepReport r = solver.solve(state.nodes, state.triangles, 0.05, Vector(0, -g), true);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("inverted"), std::string::npos) << r.failure;
  EXPECT_EQ(state.nodes.u, before.u);
  EXPECT_EQ(state.nodes.p, before.p);
  EXPECT_EQ(state.nodes.x, before.x);
  // The same solver then takes a sensible step on the same mesh.
  state.nodes.u.assign(state.nodes.size(), Vector::Zero());
  EXPECT_TRUE(solver.solve(state.nodes, state.triangles, 1e-3, Vector(0, -g), false).converged);
}

TEST(PfemStepSolver, ParticlesInNoTriangleFlyBallistically) {
  CaseState state = damBreakColumn();
  const std::size_t flying =
      state.nodes.add(Vector(0.2, 0.1), Vector(1.0, 0.5), a / 8, 99999, 0, -1, NodeFlag::isolated);
  state.nodes.p[flying] = 123.0;
  PfemStepSolver solver(StepSettings{}, water());
  const double dt = 1e-3;
  ASSERT_TRUE(solver.solve(state.nodes, state.triangles, dt, Vector(0, -g), true).converged);
  EXPECT_NEAR((state.nodes.u[flying] - Vector(1.0, 0.5 - dt * g)).norm(), 0.0, 1e-15);
  EXPECT_EQ(state.nodes.p[flying], 0.0);
  for (std::size_t n = 0; n < state.nodes.size(); ++n)
    if (state.nodes.isWall(n)) {
      EXPECT_EQ(state.nodes.u[n], Vector::Zero());
    }
}

TEST(PfemStepSolver, RefusesAChangedMeshAnnouncedAsUnchanged) {
  CaseState state = damBreakColumn();
  PfemStepSolver solver(StepSettings{}, water());
  ASSERT_TRUE(solver.solve(state.nodes, state.triangles, 1e-3, Vector(0, -g), true).converged);
  std::swap(state.triangles[0][1], state.triangles[0][2]);  // a different mesh
  EXPECT_THROW(solver.solve(state.nodes, state.triangles, 1e-3, Vector(0, -g), false),
               std::logic_error);
  state.nodes.flags[5] ^= NodeFlag::freeSurface;  // or different boundary conditions
  EXPECT_THROW(solver.solve(state.nodes, state.triangles, 1e-3, Vector(0, -g), false),
               std::logic_error);
}

// Water over a landslide layer at rest, triangulated together: element viscosities from
// 1e-3 Pa s (water) to mu + n (c + p tan phi) = 1e7 Pa s and more (the layer at rest), ten
// decades in one system. The hydrostatic state of the stratified column is exact in P1
// away from the interface (p is linear in each layer), so the steps must keep
// p = rho_w g h_w + rho_s g h_s at the bed within 1%, and everywhere within 2% of it (the
// elements across the interface mix the two densities over one spacing), and leave the
// column at rest: below 1e-6 m/s, a millionth of what g gives water in a second.
// Water over a landslide deposit in a lattice tank: the bottom 5 rows are landslide.
struct StratifiedTank {
  CaseState state;
  TransportProperties transport;
};

StratifiedTank stratifiedTank() {
  LatticeTankOptions o;
  o.columns = 8;
  o.rows = 12;
  o.spacing = 0.01;
  o.tankColumns = 9;
  o.wallRows = 14;
  CaseState state = makeLatticeTank(o);
  // The bottom 5 rows (up to y = 0.05, half a spacing above the fifth row) are landslide.
  state.nodes.materialNames = {"water", "landslide"};
  for (std::size_t n = 0; n < state.nodes.size(); ++n)
    if (!state.nodes.isWall(n)) state.nodes.material[n] = state.nodes.x[n].y() < 0.055 ? 1 : 0;
  TransportProperties t = water();
  addBinghamMohrCoulomb(t, "landslide",
                        {.density = 2000,
                         .viscosity = 1,
                         .frictionAngleDegrees = 30,
                         .cohesion = 1e4,
                         .regularization = 1000,
                         .shearModulus = std::nullopt});
  return {state, t};
}

TEST(PfemStepSolver, WaterOverALandslideAtRestKeepsTheStratifiedHydrostaticPressure) {
  auto [state, t] = stratifiedTank();
  PfemStepSolver solver(StepSettings{}, t);
  const double dt = 1e-3;
  for (int step = 0; step < 5; ++step) {
    const StepReport r = solver.solve(state.nodes, state.triangles, dt, Vector(0, -g), step == 0);
    ASSERT_TRUE(r.converged) << r.failure;
  }
  // The free surface is the top row, y = 0.12; the interface halfway between rows 5 and 6.
  const double top = 0.12, interface = 0.055;
  const double bed = 1000 * g * (top - interface) + 2000 * g * interface;
  double fastest = 0, worst = 0, worstAtBed = 0;
  for (std::size_t n = 0; n < state.nodes.size(); ++n) {
    const double y = state.nodes.x[n].y();
    const double expected =
        y >= interface ? 1000 * g * (top - y)
                       : 1000 * g * (top - interface) + 2000 * g * (interface - y);
    const double error = std::abs(state.nodes.p[n] - expected);
    if (state.nodes.isWall(n)) {
      // The bed's nodes under the column (the side walls' corners carry a wall-only p).
      if (y == 0 && state.nodes.x[n].x() > 0 && state.nodes.x[n].x() < 0.09)
        worstAtBed = std::max(worstAtBed, error);
      continue;
    }
    fastest = std::max(fastest, state.nodes.u[n].norm());
    worst = std::max(worst, error);
  }
  std::printf("fastest %.3g m/s; pressure error at the bed %.3g Pa, anywhere %.3g Pa, of %.4g Pa\n",
              fastest, worstAtBed, worst, bed);
  EXPECT_LT(worstAtBed, 0.01 * bed);
  EXPECT_LT(worst, 0.02 * bed);
  EXPECT_LT(fastest, 1e-6);
}

// The wedged-slide failure of lituyaBay (volume correction on) and granularImpact (noSlip
// bed): the volume correction asks a material at rest for a dilation rate s, and where the
// viscous stress was 2 eta D with the dilation in D, a plug of the regularized Mohr-Coulomb
// law (eta = mu + n p tan(phi)) needed the pressure p = eta s to dilate: p grew with itself
// and had no solution once n tan(phi) s >= 1, and since s ~ 1/dt_Co after failures every
// halved step failed worse. Here: dry sand (granularImpact's law, n tan(phi) = 7) at rest
// in the corner of a lattice tank (bed and left wall, noSlip), asked for s = 1/s (gain 7).
// Before the fix the steps' highest pressure grew 10-100 times per step (5.6e3, 5.3e5,
// 1.2e7, 1.5e8 Pa, hydrostatic 1.35e3); with it, 3.4e3, 2.1e4, 2.6e4, 1.6e4 Pa: bounded (in
// 12, 15, 18, 16 iterations; 1.6e4-2.2e4 Pa when the tangent was put along the element's full
// D instead of the law's D - s/2 I); since the laws take the start of the step's pressure,
// 3.4e3, 8.9e3, 1.0e4, 1.4e4 Pa in 12, 11, 9, 7). What remains is in the corner elements of
// two wall nodes, whose continuity rows the particle cannot meet (balanced by the PSPG term),
// and the yield stress where the walls make the dilation shear the sand.
TEST(PfemStepSolver, ADilationAskedOfAMohrCoulombPlugInACornerCostsNoViscousPressure) {
  const int rows = 5;
  const double spacing = 0.02;
  auto [state, transport] = sandTank(6, rows, spacing, 12, 7);
  StepSettings settings;
  settings.maxIterations = 80;
  PfemStepSolver solver(settings, transport);
  const double s = 1.0, dt = 2e-3;
  solver.setDilationRates({s});
  const double hydrostatic = 1379 * g * rows * spacing;
  double highest = 0;
  for (int step = 0; step < 4; ++step) {
    const StepReport r = solver.solve(state.nodes, state.triangles, dt, Vector(0, -g), step == 0);
    ASSERT_TRUE(r.converged) << "step " << step << ": " << r.failure;
    double stepHighest = 0;
    for (double p : state.nodes.p) stepHighest = std::max(stepHighest, std::abs(p));
    std::printf("step %d: %d iterations, highest |p| %.4g Pa\n", step, r.iterations, stepHighest);
    highest = std::max(highest, stepHighest);
    move(state.nodes, dt);
  }
  std::printf("highest |p| %.4g Pa, hydrostatic at the bed %.4g Pa\n", highest, hydrostatic);
  EXPECT_LT(highest, 30 * hydrostatic);
}

// With a state-dependent viscosity and `refactorize everyIteration` M is factorized at every
// iteration; the default (untilNearlyConverged) keeps the last M once an update is near the
// tolerance, and `refactorize whenSlow` reuses it within a step (a chord iteration): all
// reach the same fixed point, each stopping within the tolerance on the scaled update, 1e-6
// of pref = rho g L (about 1.2 kPa here), i.e. 1.2e-3 Pa; 1e-2 Pa allows for a few such
// errors accumulated over the five steps.
TEST(PfemStepSolver, AChordIterationReachesTheSameStateWithFewerFactorizations) {
  StratifiedTank picard = stratifiedTank(), nearly = stratifiedTank(), chord = stratifiedTank();
  StepSettings every, reuse;
  every.refactorize = Refactorization::everyIteration;
  every.refactorizeGiven = true;
  reuse.refactorize = Refactorization::whenSlow;
  reuse.refactorizeGiven = true;
  PfemStepSolver everyIteration(every, picard.transport),
      byDefault(StepSettings{}, nearly.transport), whenSlow(reuse, chord.transport);
  int factorizationsPicard = 0, iterationsPicard = 0, factorizationsNearly = 0,
      iterationsNearly = 0, factorizationsChord = 0;
  for (int step = 0; step < 5; ++step) {
    const StepReport a = everyIteration.solve(picard.state.nodes, picard.state.triangles, 1e-3,
                                              Vector(0, -g), step == 0);
    const StepReport b =
        whenSlow.solve(chord.state.nodes, chord.state.triangles, 1e-3, Vector(0, -g), step == 0);
    const StepReport c =
        byDefault.solve(nearly.state.nodes, nearly.state.triangles, 1e-3, Vector(0, -g), step == 0);
    ASSERT_TRUE(a.converged && b.converged && c.converged) << a.failure << b.failure << c.failure;
    factorizationsPicard += a.factorizations;
    iterationsPicard += a.iterations;
    factorizationsChord += b.factorizations;
    factorizationsNearly += c.factorizations;
    iterationsNearly += c.iterations;
  }
  EXPECT_EQ(factorizationsPicard, iterationsPicard);
  EXPECT_LT(factorizationsChord, factorizationsPicard);
  EXPECT_LT(factorizationsNearly, iterationsNearly);
  double largest = 0, largestNearly = 0;
  for (std::size_t n = 0; n < picard.state.nodes.size(); ++n) {
    largest = std::max(largest, std::abs(picard.state.nodes.p[n] - chord.state.nodes.p[n]));
    largestNearly =
        std::max(largestNearly, std::abs(picard.state.nodes.p[n] - nearly.state.nodes.p[n]));
  }
  std::printf(
      "factorizations %d (every iteration), %d of %d iterations (until nearly converged) and "
      "%d (whenSlow); pressures within %.3g and %.3g Pa\n",
      factorizationsPicard, factorizationsNearly, iterationsNearly, factorizationsChord,
      largestNearly, largest);
  EXPECT_LT(largest, 1e-2);
  EXPECT_LT(largestNearly, 1e-2);
}

// --- system/pfemSolution: the step settings -------------------------------------------

StepSettings readSettings(const std::string& text) {
  return StepSettings::read(Dictionary::fromString(text, "pfemSolution"));
}

void expectInputError(const std::string& text, const std::string& keyPath,
                      const std::string& messagePart) {
  try {
    readSettings(text);
    FAIL() << "expected an InputError for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), keyPath) << e.what();
    EXPECT_NE(std::string(e.what()).find(messagePart), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pfemSolution:"), std::string::npos) << e.what();
  }
}

TEST(StepSettings, DefaultsAndValues) {
  const StepSettings defaults = readSettings("remeshing { alpha 1.3; }");
  EXPECT_EQ(defaults.nonlinearSolver, NonlinearSolverType::anderson);
  EXPECT_EQ(defaults.tolerance, 1e-6);
  EXPECT_EQ(defaults.maxIterations, 20);
  EXPECT_EQ(defaults.andersonDepth, 3);
  EXPECT_EQ(defaults.refactorize, Refactorization::whenSlow);
  EXPECT_FALSE(defaults.refactorizeGiven);
  EXPECT_EQ(defaults.lawPressure, LawPressure::startOfStep);
  EXPECT_EQ(readSettings("nonlinear { lawPressure iterate; }").lawPressure, LawPressure::iterate);
  EXPECT_TRUE(readSettings("nonlinear { refactorize whenSlow; }").refactorizeGiven);
  // A state-dependent viscosity factorizes at every iteration until nearly converged unless
  // the key is given; constant viscosities keep the key's default.
  EXPECT_EQ(defaults.refactorizationFor(true), Refactorization::untilNearlyConverged);
  EXPECT_EQ(defaults.refactorizationFor(false), Refactorization::whenSlow);
  EXPECT_TRUE(defaults.factorizesPerIteration(true));
  EXPECT_FALSE(defaults.factorizesPerIteration(false));
  const StepSettings literal = readSettings("nonlinear { refactorize everyIteration; }");
  EXPECT_EQ(literal.refactorizationFor(true), Refactorization::everyIteration);
  EXPECT_EQ(
      readSettings("nonlinear { refactorize untilNearlyConverged; }").refactorizationFor(false),
      Refactorization::untilNearlyConverged);
  EXPECT_EQ(defaults.linearSolver, LinearSolverType::ldlt);
  EXPECT_EQ(readSettings("linear { solver mumps; }").linearSolver, LinearSolverType::mumps);
  EXPECT_EQ(defaults.tauFactor, 1.0);
  EXPECT_FALSE(defaults.includeInertia);
  // The unsymmetric system gets a pivoting LU by default.
  EXPECT_EQ(readSettings("stabilization { includeInertia yes; }").linearSolver,
            LinearSolverType::klu);
  EXPECT_EQ(readSettings("continuity { divergenceAt midpoint; }").linearSolver,
            LinearSolverType::klu);

  const StepSettings s = readSettings(
      "nonlinear { solver fixedPoint; tolerance 1e-8; maxIterations 30; andersonDepth 5; "
      "refactorize everyStep; }\n"
      "linear { solver umfpack; }\n"
      "stabilization { tauFactor 3; includeInertia no; }");
  EXPECT_EQ(s.nonlinearSolver, NonlinearSolverType::fixedPoint);
  EXPECT_EQ(s.tolerance, 1e-8);
  EXPECT_EQ(s.maxIterations, 30);
  EXPECT_EQ(s.andersonDepth, 5);
  EXPECT_EQ(s.refactorize, Refactorization::everyStep);
  EXPECT_EQ(s.linearSolver, LinearSolverType::umfpack);
  EXPECT_EQ(s.tauFactor, 3.0);
  EXPECT_FALSE(s.includeInertia);
}

// With no `linear { solver ...; }`, the laws choose: with OpenBLAS, a state-dependent
// viscosity (one factorization per iteration) takes mumps from mumpsDefaultFromUnknowns,
// constant viscosities (water: a factorization kept over several solves) from the larger
// mumpsChordDefaultFromUnknowns; with the reference BLAS both keep ldlt; a solver that
// pfemSolution names always wins.
TEST(StepSettings, TheDefaultLinearSolverFollowsTheLaws) {
  const StepSettings defaults = readSettings("remeshing { alpha 1.3; }");
  EXPECT_FALSE(defaults.linearSolverGiven);
  const LinearSolverChoice nonlinear = chooseLinearSolver(defaults, true, true);
  EXPECT_EQ(nonlinear.type, LinearSolverType::ldlt);
  EXPECT_EQ(nonlinear.mumpsFromUnknowns, mumpsDefaultFromUnknowns);
  EXPECT_NE(nonlinear.reason.find("state-dependent viscosity"), std::string::npos);
  const LinearSolverChoice water = chooseLinearSolver(defaults, false, true);
  EXPECT_EQ(water.type, LinearSolverType::ldlt);
  EXPECT_EQ(water.mumpsFromUnknowns, mumpsChordDefaultFromUnknowns);
  EXPECT_NE(water.reason.find("constant viscosities"), std::string::npos);
  EXPECT_NE(water.reason.find("several solves per factorization"), std::string::npos);
  // Its solves are dearer than ldlt's, so a chord iteration switches at larger systems.
  EXPECT_GT(mumpsChordDefaultFromUnknowns, mumpsDefaultFromUnknowns);
  // The reference BLAS makes mumps slower than ldlt: no switch.
  for (const bool stateDependent : {true, false}) {
    const LinearSolverChoice reference = chooseLinearSolver(defaults, stateDependent, false);
    EXPECT_EQ(reference.type, LinearSolverType::ldlt);
    EXPECT_EQ(reference.mumpsFromUnknowns, 0);
    EXPECT_NE(reference.reason.find("without OpenBLAS"), std::string::npos);
  }
  // What decides is the solves per factorization: a chord iteration asked for by a
  // landslide switches where water does, every iteration asked for by water where a
  // landslide does.
  EXPECT_EQ(chooseLinearSolver(readSettings("nonlinear { refactorize whenSlow; }"), true, true)
                .mumpsFromUnknowns,
            mumpsChordDefaultFromUnknowns);
  for (const bool stateDependent : {true, false})
    EXPECT_EQ(chooseLinearSolver(readSettings("nonlinear { refactorize everyIteration; }"),
                                 stateDependent, true)
                  .mumpsFromUnknowns,
              mumpsDefaultFromUnknowns);
  for (const char* name : {"ldlt", "umfpack"}) {
    const StepSettings given = readSettings(std::string("linear { solver ") + name + "; }");
    EXPECT_TRUE(given.linearSolverGiven);
    const LinearSolverChoice c = chooseLinearSolver(given, true, true);
    EXPECT_EQ(linearSolverName(c.type), name);
    EXPECT_EQ(c.mumpsFromUnknowns, 0);
    EXPECT_NE(c.reason.find("linear { solver"), std::string::npos);
  }
  const LinearSolverChoice mumps =
      chooseLinearSolver(readSettings("linear { solver mumps; }"), false, false);
  EXPECT_EQ(mumps.type, LinearSolverType::mumps);
  EXPECT_EQ(mumps.mumpsFromUnknowns, 0);
  // A solver set in code is kept as if pfemSolution had named it.
  StepSettings coded;
  coded.linearSolver = LinearSolverType::umfpack;
  EXPECT_EQ(chooseLinearSolver(coded, true, true).type, LinearSolverType::umfpack);
  EXPECT_EQ(chooseLinearSolver(coded, true, true).mumpsFromUnknowns, 0);
  // The unsymmetric system: klu, whatever the laws.
  const LinearSolverChoice inertia =
      chooseLinearSolver(readSettings("stabilization { includeInertia yes; }"), true, true);
  EXPECT_EQ(inertia.type, LinearSolverType::klu);
  EXPECT_EQ(inertia.mumpsFromUnknowns, 0);
}

// The step solver asks its own laws: the stratified tank's landslide against water alone.
TEST(PfemStepSolver, ChoosesTheLinearSolverByItsLaws) {
  const StratifiedTank tank = stratifiedTank();
  const TransportProperties waterOnly = water();
  const PfemStepSolver landslide(StepSettings{}, tank.transport), pool(StepSettings{}, waterOnly);
  EXPECT_EQ(landslide.linearSolverChoice().mumpsFromUnknowns,
            openBlasLoaded() ? mumpsDefaultFromUnknowns : 0);
  EXPECT_EQ(pool.linearSolverChoice().mumpsFromUnknowns,
            openBlasLoaded() ? mumpsChordDefaultFromUnknowns : 0);
  EXPECT_EQ(pool.linearSolverChoice().type, LinearSolverType::ldlt);
  StepSettings given;
  given.linearSolver = LinearSolverType::mumps;
  given.linearSolverGiven = true;
  EXPECT_EQ(PfemStepSolver(given, waterOnly).linearSolverChoice().type, LinearSolverType::mumps);
}

// A write starts the step solver afresh (startAfresh) with a new linear solver: it must be
// the one the laws chose, mumps from its size on, not the settings' plain ldlt. (It was:
// after the first write of a run the size switch was gone, so a restart from a folder,
// which chooses again, did not repeat the straight run.) Sand at rest in a tank, 6 889
// particles: about 21 000 unknowns, above the switch.
TEST(PfemStepSolver, StartingAfreshKeepsTheChosenLinearSolver) {
  if (!openBlasLoaded()) GTEST_SKIP() << "mumps is the default only with OpenBLAS";
  auto [state, transport] = sandTank(83, 83, 0.01, 84, 84);
  PfemStepSolver solver(StepSettings{}, transport);
  ASSERT_EQ(solver.linearSolverChoice().mumpsFromUnknowns, mumpsDefaultFromUnknowns);
  const long before = linearSolverTimes().mumpsAnalyses;
  const double dt = 1e-3;
  StepReport r = solver.solve(state.nodes, state.triangles, dt, Vector(0, -g), true);
  ASSERT_TRUE(r.converged) << r.failure;
  ASSERT_GE(r.unknowns, mumpsDefaultFromUnknowns);
  EXPECT_EQ(linearSolverTimes().mumpsAnalyses - before, 1);
  solver.startAfresh();
  r = solver.solve(state.nodes, state.triangles, dt, Vector(0, -g), false);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_EQ(linearSolverTimes().mumpsAnalyses - before, 2);
}

TEST(StepSettings, BadInputNamesTheKey) {
  expectInputError("nonlinear { tolerence 1e-6; }", "nonlinear/tolerence", "tolerance");
  expectInputError("nonlinear { tolerance -1e-6; }", "nonlinear/tolerance", "positive");
  expectInputError("nonlinear { maxIterations 0; }", "nonlinear/maxIterations", ">= 1");
  expectInputError("nonlinear { andersonDepth 0; }", "nonlinear/andersonDepth", ">= 1");
  expectInputError("nonlinear { solver newton; }", "nonlinear/solver", "fixedPoint, anderson");
  expectInputError("nonlinear { solver andersen; }", "nonlinear/solver", "did you mean 'anderson'");
  expectInputError("nonlinear { refactorize sometimes; }", "nonlinear/refactorize", "whenSlow");
  expectInputError("nonlinear { lawPressure iterates; }", "nonlinear/lawPressure",
                   "did you mean 'iterate'");
  expectInputError("linear { solver umfpak; }", "linear/solver", "did you mean 'umfpack'");
  expectInputError("linear { solver klu; ordering amd; }", "linear/ordering", "");
  expectInputError("linear { solver ldlt; }\nstabilization { includeInertia yes; }",
                   "linear/solver", "symmetric");
  expectInputError("linear { solver mumps; }\nstabilization { includeInertia yes; }",
                   "linear/solver", "solver mumps needs a symmetric matrix");
  expectInputError("linear { solver cholesky; }", "linear/solver", "mumps");
  expectInputError("stabilization { tauFactor 0; }", "stabilization/tauFactor", "positive");
  expectInputError("stabilization { tauFactor 2; includeInertia yes; }", "stabilization/tauFactor",
                   "below 2");
  expectInputError("stabilization { includeInertia maybe; }", "stabilization/includeInertia", "");
}

}  // namespace
}  // namespace pfem
