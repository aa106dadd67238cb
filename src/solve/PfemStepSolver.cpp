#include "solve/PfemStepSolver.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/InputError.hpp"
#include "fem/DofNumbering.hpp"
#include "fem/SystemAssembler.hpp"
#include "materials/ElementMaterial.hpp"
#include "materials/MaterialLaws.hpp"
#include "solve/FixedPointIteration.hpp"
#include "solve/LinearSolver.hpp"

namespace pfem {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr std::uint8_t constraintFlags = NodeFlag::wall | NodeFlag::freeSurface;

// What the numbering and the pattern depend on: the triangles and the constraint flags.
std::uint64_t connectivityFingerprint(const Nodes& nodes, const std::vector<Triangle>& triangles) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the numbers
  auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  mix(nodes.size());
  mix(triangles.size());
  for (const Triangle& t : triangles)
    for (int n : t) mix(static_cast<std::uint64_t>(n));
  for (std::uint8_t f : nodes.flags) mix(f & constraintFlags);
  return h;
}

}  // namespace

struct PfemStepSolver::Impl {
  StepSettings settings;
  MaterialLaws laws;
  fem::WallConditions wallConditions;
  LinearSolverChoice linearChoice;  // by the settings and the laws (chooseLinearSolver)
  std::unique_ptr<LinearSolver> linearSolver;
  // StepSettings::refactorizationFor this scene's laws.
  Refactorization refactorize;
  FixedPointIteration fixedPoint;

  // Per connectivity.
  bool haveConnectivity = false;
  std::uint64_t fingerprint = 0;
  fem::DofNumbering dofs;
  fem::SystemAssembler assembler;
  bool needsAnalysis = true;
  std::vector<double> elementDensity, elementViscosity;
  // Per element: the laws' prestress (an elastic phase) less the viscous stress of the volume
  // correction's dilation (materialStrainRate); empty in a scene of constant viscosities.
  std::vector<Tensor> elementPrestress;
  // Per element, for the viscosity's tangent in M (fem::addViscousTangent); empty when
  // every law is linear.
  std::vector<double> elementTangentSlope;
  std::vector<Tensor> elementStrainRate;
  std::vector<double> elementTangentProjection;        // D_law : D at the iterate (the tangent's f)
  std::vector<double> elementStabilizationViscosity;   // eta_e at the step's first iterate
  std::vector<double> dilationRates, elementDilation;  // per material; per element (or empty)
  std::vector<int> lawOfMaterial;                      // Nodes::material index -> law index

  // The last converged step on this connectivity, per node, for extrapolating the initial
  // guess: what this solver wrote (u^n, p^n), its change over that step, and the step's dt
  // (0: none). Dropped at every connectivity change (carrying it over by node id gave no
  // fewer iterations on damBreak) and by startAfresh(), so that a run restarted from a time
  // folder repeats a straight run exactly.
  struct NodeHistory {
    std::vector<std::int64_t> id;
    std::vector<Vector> velocity, velocityChange;
    std::vector<double> pressure, pressureChange;
  } history;
  // Slip walls: each slip node's neighbours along the walls (per connectivity), and u^n
  // with the slip nodes' taken at their fluid's departure point (per step); oldVelocity
  // points at nodes.u when there are none.
  std::vector<fem::WallNeighbours> wallNeighbours;
  std::vector<Vector> departureVelocity;
  const std::vector<Vector>* oldVelocity = nullptr;
  std::vector<Vector> startVelocity;  // the nodes' u^n and p^n at the start of this step
  std::vector<double> startPressure;
  bool pressureSolved = false;  // whether startPressure is a solved one (setPressureSolved)
  double lastDt = 0.0;

  // Per step (kept to avoid allocation).
  std::vector<Vector> positions;
  Eigen::VectorXd iterate, scale;
  std::string mapFailure;
  double assemblySeconds = 0.0, linearSeconds = 0.0;

  Impl(const StepSettings& s, const TransportProperties& transport,
       const fem::WallConditions& walls)
      : settings(s),
        laws(transport),
        wallConditions(walls),
        linearChoice(chooseLinearSolver(s, laws.anyNonlinear(), openBlasLoaded())),
        linearSolver(makeLinearSolver(linearChoice)),
        refactorize(s.refactorizationFor(laws.anyNonlinear())) {}

  void mapMaterials(const Nodes& nodes) {
    lawOfMaterial.clear();
    if (nodes.materialNames.empty()) {  // same order as transportProperties' phases
      for (std::size_t k = 0; k < laws.size(); ++k) lawOfMaterial.push_back(static_cast<int>(k));
      return;
    }
    for (const std::string& name : nodes.materialNames) {
      const int law = laws.index(name);
      if (law < 0) {
        std::string phases;
        for (std::size_t k = 0; k < laws.size(); ++k) phases += " " + laws[k].phaseName();
        throw InputError(SourceLocation{}, "phases",
                         "the particles' material '" + name +
                             "' is not a phase of transportProperties (phases:" + phases + ")");
      }
      lawOfMaterial.push_back(law);
    }
  }

  // The element's particles (wall nodes carry no material) and their law indices.
  int elementParticles(const Nodes& nodes, const Triangle& t, std::array<int, 3>& particle,
                       std::array<int, 3>& law) const {
    int count = 0;
    for (int n : t) {
      if (nodes.isWall(n)) continue;
      particle[count] = n;
      law[count] = lawIndexOfNode(nodes, n);
      ++count;
    }
    return count;
  }

  int lawIndexOfNode(const Nodes& nodes, int node) const {
    const int material = nodes.material[node];
    if (material < 0 || material >= static_cast<int>(lawOfMaterial.size()))
      throw std::logic_error("PfemStepSolver: particle " + std::to_string(node) +
                             " has material index " + std::to_string(material) + " outside [0, " +
                             std::to_string(lawOfMaterial.size()) + ")");
    return lawOfMaterial[material];
  }

  // rho_e and, for laws whose viscosity is a constant, eta_e (materials/ElementMaterial.hpp),
  // once per mesh. The nonlinear laws are
  // evaluated at every iteration instead (updateElementStress).
  void computeElementProperties(const Nodes& nodes, const std::vector<Triangle>& triangles) {
    elementDensity.resize(triangles.size());
    elementViscosity.resize(triangles.size());
    elementPrestress.assign(laws.anyNonlinear() || laws.anyHistory() ? triangles.size() : 0,
                            Tensor::Zero());
    elementTangentSlope.assign(laws.anyNonlinear() ? triangles.size() : 0, 0.0);
    elementStrainRate.assign(laws.anyNonlinear() ? triangles.size() : 0, Tensor::Zero());
    elementTangentProjection.assign(laws.anyNonlinear() ? triangles.size() : 0, 0.0);
    elementStabilizationViscosity.assign(laws.anyNonlinear() ? triangles.size() : 0, 0.0);
    std::array<int, 3> particle, law;
    std::array<StressResponse, 3> response;
    for (std::size_t e = 0; e < triangles.size(); ++e) {
      const int count = elementParticles(nodes, triangles[e], particle, law);
      if (count == 0)
        throw std::logic_error("PfemStepSolver: triangle " + std::to_string(e) +
                               " has wall nodes only");
      std::array<double, 3> density;
      for (int k = 0; k < count; ++k) {
        density[k] = laws[law[k]].density();
        if (!laws.anyNonlinear())
          response[k] = laws[law[k]].evaluate(Tensor::Zero(), 0.0, 0.0, 0.0, {}, {});
      }
      elementDensity[e] = pfem::elementDensity({law.data(), std::size_t(count)},
                                               {density.data(), std::size_t(count)});
      if (!laws.anyNonlinear())
        elementViscosity[e] =
            elementStress({law.data(), std::size_t(count)}, {response.data(), std::size_t(count)})
                .viscosity;
    }
  }

  // The velocity and pressure of node n in the iterate y (zero where constrained; a slip
  // wall node's velocity turned back from its wall frame).
  Vector velocityOf(const Eigen::VectorXd& y, std::size_t n) const {
    Vector v = Vector::Zero();
    for (int i = 0; i < dim; ++i)
      if (const int d = dofs.dof(n, i); d >= 0) v[i] = y[d];
    return dofs.fromUnknowns(n, v);
  }
  double pressureOf(const Eigen::VectorXd& y, std::size_t n) const {
    const int d = dofs.dof(n, fem::pressureComponent);
    return d >= 0 ? y[d] : 0.0;
  }

  std::span<const double> historyOf(const Nodes& nodes, int node,
                                    const ConstitutiveLaw& law) const {
    if (law.historySize() == 0) return {};
    return {nodes.elasticStress[node].data(), nodes.elasticStress[node].size()};
  }

  // The element's strain rate, spin, pressure and area at the iterate y on the
  // configuration `positions` (x^n + dt u(y)); false when the element is inverted there (the
  // assembly then reports it). The pressure is the one the laws see (StepSettings::
  // lawPressure): the mean of the nodes' at the start of the step, or at the iterate.
  bool elementState(const Triangle& t, const Eigen::VectorXd& y, Tensor& strainRate, double& spin,
                    double& pressure, double& area) const {
    fem::ElementPositions x;
    fem::ElementVelocities v;
    const bool fromIterate = settings.lawPressure == LawPressure::iterate || !pressureSolved;
    pressure = 0.0;
    for (int a = 0; a < fem::nodesPerElement; ++a) {
      x[a] = positions[t[a]];
      v[a] = velocityOf(y, t[a]);
      pressure += fromIterate ? pressureOf(y, t[a]) : startPressure[t[a]];
    }
    pressure /= fem::nodesPerElement;
    fem::ElementGeometry geometry;
    if (!fem::computeGeometry(x, geometry)) return false;
    area = geometry.measure;
    const Tensor gradient = fem::velocityGradient(geometry, v);
    strainRate = 0.5 * (gradient + gradient.transpose());
    spin = 0.5 * (gradient(1, 0) - gradient(0, 1));
    return true;
  }

  // The strain rate the laws see: the element's D less the dilation s_e the volume correction
  // asks for, D - (s_e/dim) I. The dilation is no deformation of the material (it undoes the
  // discretization's volume error), so it must neither shear the law nor stress it: the
  // viscous stress 2 eta (s_e/dim) I that the assembled 2 eta D would give it is taken back
  // through the prestress (updateElementStress). Where eta depends on the state it has to
  // be: a plug of the regularized Mohr-Coulomb law (eta = mu + n p tan(phi)) had to pay
  // p = eta s_e to dilate, which has no solution once n tan(phi) s_e >= 1, and s_e ~ 1/dt_Co
  // grows after failures (doc/theory.md, "Volume audit and correction"). A constant viscosity
  // has no such feedback (eta s_e is 1e-5 Pa for water) and keeps its assembly as it was.
  Tensor materialStrainRate(std::size_t e, const Tensor& strainRate) const {
    if (elementDilation.empty() || elementDilation[e] == 0.0) return strainRate;
    return strainRate - (elementDilation[e] / dim) * Tensor::Identity();
  }

  // eta_e and the prestress of every element at the iterate y, from each particle's law at
  // the element's (D, w, p) and the particle's history at the start of the step: the
  // viscosity update of the fixed-point map, in the same map as the geometry.
  void updateElementStress(const Nodes& nodes, const std::vector<Triangle>& triangles, double dt,
                           const Eigen::VectorXd& y) {
    std::array<int, 3> particle, law;
    std::array<StressResponse, 3> response;
    std::array<double, 3> scratch;  // a history's end-of-step values, not kept here
    for (std::size_t e = 0; e < triangles.size(); ++e) {
      Tensor strainRate;
      double spin, pressure, area;
      if (!elementState(triangles[e], y, strainRate, spin, pressure, area)) continue;
      const Tensor lawStrainRate = materialStrainRate(e, strainRate);
      const int count = elementParticles(nodes, triangles[e], particle, law);
      for (int k = 0; k < count; ++k) {
        const ConstitutiveLaw& l = laws[law[k]];
        response[k] =
            l.evaluate(lawStrainRate, spin, pressure, dt, historyOf(nodes, particle[k], l),
                       {scratch.data(), std::size_t(l.historySize())});
      }
      const StressResponse stress =
          elementStress({law.data(), std::size_t(count)}, {response.data(), std::size_t(count)});
      elementViscosity[e] = stress.viscosity;
      elementPrestress[e] = stress.prestress;
      if (lawStrainRate != strainRate)
        elementPrestress[e] -= (2.0 * stress.viscosity) * (strainRate - lawStrainRate);
      // The tangent is the law's own, at the strain rate it was evaluated at: the viscous
      // stress is 2 eta(|D'|) D' with D' = D - (s_e/dim) I and s_e fixed in the step, so
      // d tau = 2 eta dD + (4 eta'/|D'|)(D':dD) D', the rank-one term along D' (the dilation's
      // part of the stress, 2 eta (s_e/dim) I through the prestress, has its tangent in it).
      // Its right-hand side A slope (D':D) b then cancels its matrix term at the iterate
      // exactly, so the map keeps its fixed point. The slope of D' on the element's full D
      // (first tried) made M inconsistent where it matters most: in a plug |D'| -> 0 while D
      // keeps the dilation's (s_e/2) I, so the term A (4 eta'/|D'|) (s_e/2)^2 grad N grad N^T
      // grew without bound, negative; binghamFilm (h/20) took 28.6 iterations per step and 657
      // factorizations instead of 12.2 and 179 with the law's own tangent (main: 12.8, 192).
      elementStrainRate[e] = lawStrainRate;
      elementTangentProjection[e] = lawStrainRate == strainRate
                                        ? strainRate.squaredNorm()
                                        : lawStrainRate.cwiseProduct(strainRate).sum();
      // The slope 4 eta'/s of the tangent, with eta + s eta', the tangent in D's own direction,
      // kept at least minTangentFraction of eta: the full tangent (mu + n tau_y exp(-n s),
      // down to mu) makes the iterations overshoot from plug to flow and back. On binghamFilm
      // at h/10 (Anderson depth 3), 1 (Picard), 0.3, 0.1 and 0.03 took 14.2, 9.0, 14.0 and
      // 19.4 iterations per step. None where s is below 1e-12 |eta'|/eta (about 1e-12/n): the
      // term, of size s eta', is then negligible beside eta and 4 eta'/s would risk 0 * inf.
      const double rate = shearRate(lawStrainRate);
      elementTangentSlope[e] = 0.0;
      if (withTangent && rate > 0 &&
          rate * stress.viscosity > 1e-12 * std::abs(stress.viscositySlope)) {
        const double limitedSlope =
            std::max(stress.viscositySlope, -(1.0 - minTangentFraction) * stress.viscosity / rate);
        elementTangentSlope[e] = 4.0 * limitedSlope / rate;
      }
    }
  }

  // The particles' history at the end of a converged step (the iterate y): each particle's
  // law at each of its elements, weighted by the element's area.
  void commitHistory(Nodes& nodes, const std::vector<Triangle>& triangles, double dt,
                     const Eigen::VectorXd& y) {
    if (!laws.anyHistory()) return;
    moveToIterate(nodes, dt, y);
    std::vector<std::array<double, 3>> sum(nodes.size(), {0.0, 0.0, 0.0});
    std::vector<double> weight(nodes.size(), 0.0);
    std::array<int, 3> particle, law;
    std::array<double, 3> updated;
    for (std::size_t e = 0; e < triangles.size(); ++e) {
      const Triangle& t = triangles[e];
      Tensor strainRate;
      double spin, pressure, area;
      if (!elementState(t, y, strainRate, spin, pressure, area)) continue;
      const Tensor lawStrainRate = materialStrainRate(e, strainRate);
      const int count = elementParticles(nodes, t, particle, law);
      for (int k = 0; k < count; ++k) {
        const ConstitutiveLaw& l = laws[law[k]];
        if (l.historySize() == 0) continue;
        l.evaluate(lawStrainRate, spin, pressure, dt, historyOf(nodes, particle[k], l), updated);
        for (int c = 0; c < 3; ++c) sum[particle[k]][c] += area * updated[c];
        weight[particle[k]] += area;
      }
    }
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (weight[n] > 0)
        for (int c = 0; c < 3; ++c) nodes.elasticStress[n][c] = sum[n][c] / weight[n];
  }

  // s_e: the mean of the rates of the element's particles' materials; empty when all are 0.
  void computeElementDilation(const Nodes& nodes, const std::vector<Triangle>& triangles) {
    elementDilation.clear();
    if (std::all_of(dilationRates.begin(), dilationRates.end(), [](double r) { return r == 0; }))
      return;
    elementDilation.resize(triangles.size());
    for (std::size_t e = 0; e < triangles.size(); ++e) {
      double sum = 0.0;
      int particles = 0;
      for (int n : triangles[e]) {
        if (nodes.isWall(n)) continue;
        const int material = nodes.material[n];
        if (material >= 0 && material < static_cast<int>(dilationRates.size()))
          sum += dilationRates[material];
        ++particles;
      }
      elementDilation[e] = particles > 0 ? sum / particles : 0.0;
    }
  }

  void setConnectivity(Nodes& nodes, const std::vector<Triangle>& triangles) {
    mapMaterials(nodes);
    const std::vector<fem::NodeConstraint> constraints = wallConditions.constraints(nodes);
    dofs = fem::DofNumbering(constraints, triangles);
    assembler.buildPattern(dofs, triangles,
                           wallConditions.slipBoundary(nodes, triangles, constraints));
    wallConditions.startArrivingSlipNodes(nodes, triangles, constraints);
    wallNeighbours = wallConditions.neighboursAlongWalls(nodes, constraints);
    computeElementProperties(nodes, triangles);
    needsAnalysis = true;
    haveFactorization = false;
    haveConnectivity = true;
    lastDt = 0.0;
  }

  // Velocity and pressure references of the convergence test (the update is measured as
  // max(|du|/Uref, |dp|/pref)): Uref = max(|u^n|, sqrt(|b| L)), pref = rho |b| L, with L
  // the size of the fluid's bounding box. Without body force: rho Uref^2, and Uref = L/dt
  // while the fluid is at rest.
  void computeScale(const Nodes& nodes, double dt, const Vector& bodyForce) {
    Vector low = Vector::Constant(1e300), high = Vector::Constant(-1e300);
    double maxSpeed = 0.0;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (!dofs.isActive(n) || nodes.isWall(n)) continue;
      low = low.cwiseMin(nodes.x[n]);
      high = high.cwiseMax(nodes.x[n]);
      maxSpeed = std::max(maxSpeed, nodes.u[n].norm());
    }
    const double size = (high - low).maxCoeff();
    const double g = bodyForce.norm();
    double velocity = std::max(maxSpeed, std::sqrt(g * size));
    // Without gravity, speeds that move no particle by a millionth of the fluid's size in a
    // step are rest: measured against them the update would have to fall below round-off
    // (the volume correction's dilation of a drift of 1e-15 gives such speeds).
    if (!(velocity > 1e-6 * size / dt)) velocity = size / dt;
    double pressure = laws.maxDensity() * g * size;
    if (!(pressure > 0)) pressure = laws.maxDensity() * velocity * velocity;
    scale.resize(dofs.size());
    for (std::size_t n = 0; n < nodes.size(); ++n)
      for (int c = 0; c < fem::dofsPerNode; ++c)
        if (const int d = dofs.dof(n, c); d >= 0)
          scale[d] = c == fem::pressureComponent ? 1.0 / pressure : 1.0 / velocity;
  }

  // Factorization state (see StepSettings::refactorize).
  bool haveFactorization = false;  // of the current pattern
  bool factorizeNext = false;      // at the next evaluation of G
  bool refactorizeNextStep = false;
  bool freshThisStep = false;  // M was factorized during this attempt
  double factorizedDt = 0.0;
  int factorizations = 0;
  double previousUpdate = 0.0;  // |G(y) - y| of the last evaluation, scaled
  int evaluations = 0;
  double tolerance = 0.0;
  Eigen::VectorXd residual;

  // Chosen on damBreak columns (benchmarks/linearSolvers/README.md): the total cost is flat
  // around this value, and falls with it on finer cases, where factorizing is dearer.
  static constexpr double slowContraction = 0.3;
  // The contraction check (below) looks only at updates above this many tolerances: nearer,
  // the step is about to converge anyway.
  static constexpr double checkedAboveTolerances = 10.0;
  // untilNearlyConverged keeps M once an update is below this many tolerances: on the
  // sliding block (0.02 m, to 0.15 s) 10, 30 and 100 took 34%, 42% and 49% fewer
  // factorizations than every iteration for 0, -2 and +2% iterations, but from 30 on the
  // deposit at rest (submergedLandslide/atRest) drifted to another static state (bed force
  // +5.6% against +1.24%; 10 and 3 keep +1.24%). Below checkedAboveTolerances a chord update
  // that does not contract is not checked: it can only stall, and then the step's retry
  // factorizes at every iterate.
  static constexpr double nearConvergence = 10.0;
  static constexpr double minTangentFraction = 0.3;
  // Whether M carries the viscosity's tangent (the first attempt of a step; the retry of a
  // failed one goes without, see solve()).
  bool withTangent = true;
  // Whether every evaluation of G factorizes M afresh (the retry of a failed step with a
  // state-dependent viscosity).
  bool factorizeEveryIterate = false;
  static constexpr double dtChangeForRefactorization = 0.1;

  // G(y) = y + M^-1 (f(x(y)) - A(x(y)) y) with x(y) = x^n + dt u(y); M = A(x(y)) when it is
  // factorized at this y, and then G(y) = A^-1 f.
  // y0 = y^n + (dt/dt_n)(y^n - y^{n-1}) for the values that the caller left as this solver
  // wrote them (particle motion may stop a particle at a wall): it starts the iteration a
  // step's change in acceleration from the solution instead of a whole step's acceleration.
  // Returns whether any value was extrapolated.
  bool extrapolate(const Nodes& nodes, double dt) {
    if (!(lastDt > 0) || history.id != nodes.id) return false;
    bool changed = false;
    const double ratio = dt / lastDt;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const std::size_t k = n;
      const auto& d = dofs.dofs(n);
      if (nodes.u[n] == history.velocity[k]) {
        const Vector change = dofs.toUnknowns(n, history.velocityChange[k]);
        for (int i = 0; i < dim; ++i)
          if (d[i] >= 0) {
            iterate[d[i]] += ratio * change[i];
            changed = true;
          }
      }
      const int dp = d[fem::pressureComponent];
      if (dp >= 0 && nodes.p[n] == history.pressure[k]) {
        iterate[dp] += ratio * history.pressureChange[k];
        changed = true;
      }
    }
    return changed;
  }

  void recordHistory(const Nodes& nodes, double dt) {
    history.id = nodes.id;
    history.velocity = nodes.u;
    history.pressure = nodes.p;
    history.velocityChange.resize(nodes.size());
    history.pressureChange.resize(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      history.velocityChange[n] = nodes.u[n] - startVelocity[n];
      history.pressureChange[n] = nodes.p[n] - startPressure[n];
    }
    lastDt = dt;
  }

  // positions = x^n + dt u(y), the configuration of the iterate y.
  void moveToIterate(const Nodes& nodes, double dt, const Eigen::VectorXd& y) {
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      Vector x = nodes.x[n];
      if (!nodes.isWall(n))  // a slip wall node has velocity unknowns but stays in place
        for (int i = 0; i < dim; ++i)
          if (const int d = dofs.dof(n, i); d >= 0) x[i] += dt * y[d];
      positions[n] = x;
    }
  }

  bool evaluate(const Nodes& nodes, double dt, const fem::AssemblyParameters& parameters,
                const Eigen::VectorXd& y, Eigen::VectorXd& g) {
    const Clock::time_point start = Clock::now();
    moveToIterate(nodes, dt, y);
    if (laws.anyNonlinear()) {
      updateElementStress(nodes, assembler.elements(), dt, y);
      if (evaluations == 0) elementStabilizationViscosity = elementViscosity;
    }
    // A state-dependent viscosity changes the matrix at every iterate, but the residual
    // always has the iterate's own viscosity: an M factorized at an earlier iterate of the
    // step (with its tangent) gives a chord iteration with the same fixed point
    // (StepSettings::refactorize says when such a scene uses it).
    // untilNearlyConverged: near the fixed point the last M of this step serves on.
    const bool nearlyConverged =
        evaluations > 0 && freshThisStep && previousUpdate < nearConvergence * tolerance;
    const bool factorize =
        factorizeNext || !haveFactorization || factorizeEveryIterate ||
        refactorize == Refactorization::everyIteration ||
        (refactorize == Refactorization::untilNearlyConverged && !nearlyConverged);
    // A fresh factorization needs the matrix; the chord iterations only the residual.
    const long inverted = factorize ? assembler.assemble(positions, *oldVelocity, elementDensity,
                                                         elementViscosity, parameters, &y)
                                    : assembler.residual(positions, *oldVelocity, elementDensity,
                                                         elementViscosity, parameters, y, residual);
    const Clock::time_point assembled = Clock::now();
    assemblySeconds += std::chrono::duration<double>(assembled - start).count();
    if (inverted >= 0) {
      const Triangle& t = assembler.elements()[inverted];
      mapFailure = "triangle " + std::to_string(inverted) + " (nodes " + std::to_string(t[0]) +
                   " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
                   ") is inverted or degenerate at x^n + dt u";
      return false;
    }
    bool ok = true;
    if (factorize) {
      if (needsAnalysis) {
        // After the first assembly, so that analyses that look at values see real ones.
        linearSolver->analyzePattern(assembler.matrix());
        needsAnalysis = false;
      }
      haveFactorization = ok = linearSolver->factorize(assembler.matrix());
      factorizeNext = false;
      freshThisStep = true;
      factorizedDt = dt;
      ++factorizations;
      if (ok) linearSolver->solve(assembler.rhs(), g);
    } else {
      linearSolver->solve(residual, g);
      g += y;
    }
    linearSeconds += secondsSince(assembled);
    if (!ok) {
      mapFailure = linearSolver->failure();
      return false;
    }
    if (!g.allFinite()) {
      mapFailure = "the linear solve gave non-finite values";
      return false;
    }
    // A slowly contracting iteration with an old M: refactorize at the next step, or, where
    // the viscosity depends on the iterate (M drifts within the step), at the next iterate.
    const double update = (g - y).cwiseProduct(scale).lpNorm<Eigen::Infinity>();
    if (!factorize && evaluations > 0 && previousUpdate > checkedAboveTolerances * tolerance &&
        update > slowContraction * previousUpdate) {
      if (laws.anyNonlinear())
        factorizeNext = true;
      else
        refactorizeNextStep = true;
    }
    previousUpdate = update;
    ++evaluations;
    return true;
  }
};

PfemStepSolver::PfemStepSolver(const StepSettings& settings, const TransportProperties& transport,
                               const fem::WallConditions& wallConditions)
    : impl_(std::make_unique<Impl>(settings, transport, wallConditions)) {}

PfemStepSolver::~PfemStepSolver() = default;

void PfemStepSolver::setPressureSolved(bool solved) { impl_->pressureSolved = solved; }

const StepSettings& PfemStepSolver::settings() const { return impl_->settings; }

const LinearSolverChoice& PfemStepSolver::linearSolverChoice() const { return impl_->linearChoice; }

void PfemStepSolver::startAfresh() {
  Impl& m = *impl_;
  m.lastDt = 0.0;  // no history to extrapolate from
  // A new linear solver, analysed again: KLU, say, would otherwise refactorize with the
  // pivots of an earlier matrix where a new solver pivots afresh. The same choice as at the
  // start (chooseLinearSolver: mumps from its size on, say), not just the settings' type.
  m.linearSolver = makeLinearSolver(m.linearChoice);
  m.needsAnalysis = true;
  m.haveFactorization = false;
  m.refactorizeNextStep = false;
  m.factorizedDt = 0.0;
}

void PfemStepSolver::setDilationRates(const std::vector<double>& ratePerMaterial) {
  impl_->dilationRates = ratePerMaterial;
}

StepReport PfemStepSolver::solve(Nodes& nodes, const std::vector<Triangle>& triangles, double dt,
                                 const Vector& bodyForce, bool connectivityChanged) {
  const Clock::time_point start = Clock::now();
  Impl& m = *impl_;
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("PfemStepSolver::solve: dt must be positive, got " +
                                std::to_string(dt));
  nodes.checkConsistent();
  // A case meshed before its material had an elastic phase starts from zero elastic stress.
  if (m.laws.anyHistory() && nodes.elasticStress.size() != nodes.size())
    nodes.elasticStress.assign(nodes.size(), {0.0, 0.0, 0.0});

  const std::uint64_t fingerprint = connectivityFingerprint(nodes, triangles);
  if (connectivityChanged || !m.haveConnectivity) {
    m.setConnectivity(nodes, triangles);
    m.fingerprint = fingerprint;
  } else if (fingerprint != m.fingerprint) {
    throw std::logic_error(
        "PfemStepSolver::solve: the triangles, node count or wall/free-surface flags changed "
        "but connectivityChanged is false");
  }

  StepReport report;
  report.unknowns = m.dofs.size();
  m.assemblySeconds = m.linearSeconds = 0.0;
  m.positions.resize(nodes.size());

  // Initial guess: u^n, p^n.
  m.iterate.resize(m.dofs.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const auto& d = m.dofs.dofs(n);
    const Vector u = m.dofs.toUnknowns(n, nodes.u[n]);  // a slip wall node's in its wall frame
    for (int i = 0; i < dim; ++i)
      if (d[i] >= 0) m.iterate[d[i]] = u[i];
    if (d[fem::pressureComponent] >= 0) m.iterate[d[fem::pressureComponent]] = nodes.p[n];
  }
  m.startVelocity = nodes.u;
  m.oldVelocity = &nodes.u;
  if (!m.wallNeighbours.empty()) {
    m.departureVelocity = nodes.u;
    fem::departureVelocities(m.wallNeighbours, m.dofs, nodes, dt, m.departureVelocity);
    m.oldVelocity = &m.departureVelocity;
  }
  m.startPressure = nodes.p;
  const Eigen::VectorXd plainGuess = m.iterate;
  const bool extrapolated = m.extrapolate(nodes, dt);
  m.computeScale(nodes, dt, bodyForce);

  m.computeElementDilation(nodes, triangles);
  const fem::AssemblyParameters parameters{dt,
                                           bodyForce,
                                           m.settings.tauFactor,
                                           m.settings.includeInertia,
                                           m.settings.midpointDivergence ? &nodes.x : nullptr,
                                           m.elementDilation,
                                           m.elementPrestress,
                                           m.elementTangentSlope,
                                           m.elementStrainRate,
                                           m.elementTangentProjection,
                                           m.elementStabilizationViscosity};
  const FixedPointIteration::Map map = [&](const Eigen::VectorXd& y, Eigen::VectorXd& g) {
    return m.evaluate(nodes, dt, parameters, y, g);
  };
  const int depth =
      m.settings.nonlinearSolver == NonlinearSolverType::anderson ? m.settings.andersonDepth : 0;
  m.tolerance = m.settings.tolerance;
  m.factorizations = 0;
  FixedPointIteration::Result result;
  int iterations = 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const bool dtMoved = std::abs(dt / m.factorizedDt - 1.0) > Impl::dtChangeForRefactorization;
    // A state-dependent viscosity starts each step from a fresh M: the viscosity of the
    // step's first iterate may be far from the one an earlier step factorized.
    m.factorizeNext = m.refactorize != Refactorization::whenSlow || m.refactorizeNextStep ||
                      dtMoved || attempt > 0 || m.laws.anyNonlinear();
    m.factorizeEveryIterate = attempt > 0 && m.laws.anyNonlinear();
    m.refactorizeNextStep = false;
    m.freshThisStep = false;
    m.evaluations = 0;
    m.previousUpdate = 0.0;
    m.mapFailure.clear();
    if (attempt > 0) m.iterate = plainGuess;
    m.withTangent = attempt == 0;
    result = m.fixedPoint.solve(m.iterate, m.scale, map, depth, m.settings.tolerance,
                                m.settings.maxIterations, &m.mapFailure);
    iterations += result.iterations;
    // A failure may be the fault of the extrapolated guess (it can invert a sliver at the
    // free surface before the iteration starts) or of a matrix factorized at an earlier
    // step: try once more from (u^n, p^n) with a fresh factorization. With a
    // state-dependent viscosity the retry also leaves the tangent out of M: the secant
    // (Picard) iteration converges more slowly but where the tangent's may swing between
    // plug and flow.
    if (result.converged ||
        (attempt == 0 && !extrapolated && m.freshThisStep && !m.laws.anyNonlinear()))
      break;
  }
  result.iterations = iterations;
  report.factorizations = m.factorizations;

  report.converged = result.converged;
  report.iterations = result.iterations;
  report.residual = result.updateNorm;
  report.failure = result.failure;
  if (report.converged) {
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const bool wall = nodes.isWall(n);
      if (!m.dofs.isActive(n)) {
        // In no element: a wall node is at rest, a particle flies ballistically.
        nodes.u[n] = wall ? Vector::Zero() : Vector(nodes.u[n] + dt * bodyForce);
        nodes.p[n] = 0.0;
        continue;
      }
      const auto& d = m.dofs.dofs(n);
      // u = 0 at a noSlip wall node; a slip wall node keeps its fluid velocity (it does not
      // move: the particle motion moves particles only).
      Vector u;
      for (int i = 0; i < dim; ++i) u[i] = d[i] >= 0 ? m.iterate[d[i]] : 0.0;
      nodes.u[n] = m.dofs.fromUnknowns(n, u);
      const int dp = d[fem::pressureComponent];
      nodes.p[n] = dp >= 0 ? m.iterate[dp] : 0.0;
    }
    m.commitHistory(nodes, triangles, dt, m.iterate);
    m.recordHistory(nodes, dt);
    m.pressureSolved = true;
  }
  report.assemblySeconds = m.assemblySeconds;
  report.linearSolveSeconds = m.linearSeconds;
  report.otherSeconds =
      std::max(0.0, secondsSince(start) - report.assemblySeconds - report.linearSolveSeconds);
  return report;
}

}  // namespace pfem
