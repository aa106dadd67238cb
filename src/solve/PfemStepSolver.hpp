#pragma once
// One PFEM step on a given mesh (doc/theory.md, "The fixed-point map"): backward Euler for
// (u^{n+1}, p^{n+1}) on the configuration x^{n+1} = x^n + dt u^{n+1}, P1/P1 with PSPG
// (fem/P1Element.hpp), solved as the fixed point y = G(y), y = (u, p) of all unknowns,
// where G(y) assembles the monolithic system A(x) y = f(x) on x = x^n + dt u(y) and solves
// it with a sparse direct solver, G(y) = y + M^-1 (f - A y), M a factorization of A at this
// or an earlier iterate (StepSettings::refactorize). KINSOL iterates G (plain or
// Anderson-accelerated).
//
// The caller (the time loop) owns remeshing and particle motion:
//   StepReport r = solver.solve(state.nodes, state.triangles, dt, b, remeshedSinceLastCall);
//   if (!r.converged) { halve dt and retry: nodes are untouched }  else move particles.
#include <memory>
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "fem/WallConditions.hpp"
#include "materials/TransportProperties.hpp"
#include "solve/StepSettings.hpp"

namespace pfem {

struct StepReport {
  bool converged = false;
  int iterations = 0;      // evaluations of G (an assembly or a residual each)
  int factorizations = 0;  // numeric factorizations (see StepSettings::refactorize)
  double residual = 0.0;   // last scaled update max(|du|/Uref, |dp|/pref)
  double assemblySeconds = 0.0;
  double linearSolveSeconds = 0.0;  // symbolic analysis (after a remesh), factorizations, solves
  double otherSeconds = 0.0;        // the rest of solve(): numbering, pattern, KINSOL, copies
  std::string failure;              // why it did not converge (empty on success)
  int unknowns = 0;                 // size of the system
};

class PfemStepSolver {
 public:
  // InputError when a phase's transportModel is not available. wallConditions: each
  // patch's (default: every wall noSlip).
  PfemStepSolver(const StepSettings& settings, const TransportProperties& transport,
                 const fem::WallConditions& wallConditions = fem::WallConditions{});
  ~PfemStepSolver();
  PfemStepSolver(const PfemStepSolver&) = delete;
  PfemStepSolver& operator=(const PfemStepSolver&) = delete;

  // `nodes` hold x^n, u^n and p^n (the initial guess of the pressure), and the flags the
  // mesher set for `triangles` (counter-clockwise). On success writes u^{n+1} and p^{n+1}
  // into nodes.u and nodes.p (not x: the caller moves the particles); particles in no
  // triangle move ballistically (u += dt b, p = 0); noSlip wall nodes get u = 0, slip
  // wall nodes the fluid's tangential velocity there (they do not move), and wall nodes in
  // no triangle u = 0 and p = 0. After a change of connectivity, a slip wall node that the
  // mesh has just reached takes the velocity of the fluid arriving there as its u^n
  // (fem::WallConditions::startArrivingSlipNodes), also when the step then fails. On failure (no
  // convergence, an inverted element, a singular matrix) leaves `nodes` unchanged and says why, so
  // that the caller can retry with a shorter dt.
  //
  // connectivityChanged: true after a remesh (or any change of triangles, node count or
  // wall/free-surface flags): new numbering, sparse pattern and symbolic analysis. False
  // reuses them and only refactorizes; passing false after such a change is a logic_error.
  // A failed call leaves the solver consistent: a retry with a shorter dt may pass false.
  // After a change of connectivity the next solve starts from (u^n, p^n) with a fresh
  // factorization; startAfresh() gives that start on an unchanged mesh (after a write).
  // bodyForce: b = g - a_ground(t), the same everywhere.
  StepReport solve(Nodes& nodes, const std::vector<Triangle>& triangles, double dt,
                   const Vector& bodyForce, bool connectivityChanged);

  // The divergence that the continuity equation of each material asks for at the next
  // solve() calls (VolumeCorrection), indexed like Nodes::materialNames; an element takes
  // the mean over its particles. Empty (the default) or all zero: div u = 0.
  void setDilationRates(const std::vector<double>& ratePerMaterial);

  // The next solve() starts as a new solver on the same mesh would: from (u^n, p^n), not
  // an extrapolated guess, and with a fresh factorization. A run restarted from a time
  // folder then repeats the straight run that called this after writing the folder.
  void startAfresh();

  // Whether nodes.p at the next solve() is a solved pressure (a step's, or that of a time
  // folder the solver wrote), which the laws then take as the start of the step's
  // (StepSettings::lawPressure); false (the default) at a run's first step from the
  // mesher's p = 0, where a frictional law would see no strength: that step's laws take
  // the iterate's. Each successful solve() sets it.
  void setPressureSolved(bool solved);

  const StepSettings& settings() const;
  // The linear solver chosen for the settings and this scene's laws, and why.
  const LinearSolverChoice& linearSolverChoice() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pfem
