#pragma once
// The step solver's part of system/pfemSolution (the time loop reads the rest):
//
//   nonlinear
//   {
//       solver         anderson;  // fixedPoint | anderson (KINSOL KIN_FP with Anderson
//                                 // acceleration of depth andersonDepth)
//       tolerance      1e-6;      // on the scaled update max(|du|/Uref, |dp|/pref)
//       maxIterations  20;
//       andersonDepth  3;
//       refactorize    whenSlow;  // everyIteration | untilNearlyConverged | everyStep |
//                                 // whenSlow (see below)
//       lawPressure    startOfStep; // startOfStep | iterate (see below)
//   }
//   linear        { solver ldlt; }   // ldlt | mumps | klu | umfpack | sparseLU; default:
//                 // when the system is symmetric (includeInertia no, divergenceAt end), ldlt,
//                 // and with OpenBLAS mumps for systems from 20000 unknowns in a scene that
//                 // factorizes at every iteration (a state-dependent viscosity), from 30000
//                 // where a factorization serves several solves (water); else klu
//                 // (chooseLinearSolver; benchmarks/scaling/README.md, "MUMPS by default")
//   stabilization { tauFactor 1; includeInertia no; }
//                 // includeInertia yes adds rho (u - u^n)/dt to the PSPG residual: the
//                 // consistent form, but the matrix is then unsymmetric (LU instead of
//                 // LDL^T); on damBreak and sloshing it changed the front by less than the
//                 // run-to-run scatter and the sloshing period a little (the README's table)
//   continuity    { divergenceAt end; }    // end | midpoint (of the step). The midpoint
//                 // conserves the area of an element whose constraint holds exactly
//                 // (fem/P1Element.hpp), but on damBreak it drifted several times more
//                 // in volume than the end of the step, which is the default.
//
// Every sub-dictionary and key is optional; the defaults are the values above.
//
// refactorize: the fixed-point map is G(y) = y + M^-1 (f(x(y)) - A(x(y)) y), whose fixed
// point A(x(y)) y = f(x(y)) does not depend on M, the last factorized matrix. With
// everyIteration, M = A(x(y)) (Picard: G(y) = A^-1 f); with everyStep, M is factorized at the
// first iterate of each step (chord); with whenSlow, M is kept across steps and refactorized
// after a remesh, when dt moved by more than 10 % since, or when an iteration contracted
// by less than a factor 0.3 (then at the next step; a step that fails with an old M is
// retried once with a fresh one). At damBreak sizes a factorization costs as much as several
// iterations (benchmarks/linearSolvers/README.md), hence the default.
// With untilNearlyConverged, M = A(x(y)) at every iterate until an update is within
// 10 tolerances of converged; from there M, this step's latest, is kept:
// near its fixed point the viscosity barely moves, and one more iteration with the last M
// (its tangent included) costs a solve where a factorization costs 10-60 (Shamanskii's
// modified Newton). A scene with a state-dependent viscosity (a BinghamMohrCoulomb
// material) does this unless `refactorize` is given: the matrix changes with the viscosity
// at each iterate, and where it swings between plug and flow (a landslide entering water)
// the chord iteration from a step's first iterate needs many more iterations and retries.
// On the flagship (submergedLandslide) untilNearlyConverged took 24% fewer factorizations
// than everyIteration (benchmarks/scaling/README.md, "Until nearly converged"). Given everyStep or
// whenSlow, such a scene factorizes at the first iterate of each step, again within the step when
// an update shrinks by less than the factor 0.3, and at every iterate in the retry of a failed
// step: on a steady layer (the films) that halves the wall time (benchmarks/landslide/README.md).
//
// lawPressure: the pressure a pressure-dependent law (BinghamMohrCoulomb's yield stress
// c + p tan(phi)) sees within a step: the element's at the start of the step (the last
// converged one), or the iterate's. With the iterate's, the viscosity eta ~ n p tan(phi) of
// a plug and the pressure its viscous stress needs feed each other within the step, and
// where the flow is forced (a fast slide running into a pinned corner) the step has no
// solution once that loop gains more than 1: lituyaBay at 11.3 m stopped at t = 2.2 s with
// 6e10 Pa in the ramp-bed corner, failing at every dt down to minDeltaT. From the start of
// the step the loop is broken within the step; across steps the pressure stays that of the
// flow (doc/theory.md, "The viscosity in the fixed-point map").
#include "io/Dictionary.hpp"
#include "solve/LinearSolver.hpp"

namespace pfem {

enum class NonlinearSolverType { fixedPoint, anderson };
enum class Refactorization { everyIteration, untilNearlyConverged, everyStep, whenSlow };
enum class LawPressure { startOfStep, iterate };

struct StepSettings {
  NonlinearSolverType nonlinearSolver = NonlinearSolverType::anderson;
  double tolerance = 1e-6;
  int maxIterations = 20;
  int andersonDepth = 3;
  Refactorization refactorize = Refactorization::whenSlow;
  // Whether pfemSolution gave `refactorize`: a scene with a state-dependent viscosity then
  // follows it, and otherwise refactorizes at every iteration (see above).
  bool refactorizeGiven = false;
  LawPressure lawPressure = LawPressure::startOfStep;
  // The fastest on damBreak-sized systems, as accurate as the others, and KLU where a
  // matrix would need pivoting (benchmarks/linearSolvers/README.md).
  LinearSolverType linearSolver = LinearSolverType::ldlt;
  // Whether pfemSolution gave `linear { solver ...; }`: otherwise the scene's laws choose
  // (chooseLinearSolver).
  bool linearSolverGiven = false;
  double tauFactor = 1.0;
  bool includeInertia = false;
  bool midpointDivergence = false;

  // Whether the step matrix is symmetric (what the ldlt solver needs).
  bool symmetricSystem() const { return !includeInertia && !midpointDivergence; }
  // The linear solver when pfemSolution names none: ldlt for the symmetric system, else klu.
  LinearSolverType defaultLinearSolver() const {
    return symmetricSystem() ? LinearSolverType::ldlt : LinearSolverType::klu;
  }

  // When a scene refactorizes: `refactorize`, or untilNearlyConverged in a scene with a
  // state-dependent viscosity that did not give the key (see above).
  Refactorization refactorizationFor(bool stateDependentViscosity) const {
    return refactorizeGiven || !stateDependentViscosity ? refactorize
                                                        : Refactorization::untilNearlyConverged;
  }
  // Whether a scene refactorizes at (nearly) every iteration: one solve per factorization.
  bool factorizesPerIteration(bool stateDependentViscosity) const {
    const Refactorization when = refactorizationFor(stateDependentViscosity);
    return when == Refactorization::everyIteration || when == Refactorization::untilNearlyConverged;
  }

  // Reads the `nonlinear`, `linear`, `stabilization` and `continuity` sub-dictionaries of
  // pfemSolution (checkKeys on those only). InputError, with the key path, on a bad value.
  static StepSettings read(const Dictionary& pfemSolution);
};

// From this many unknowns a scene that factorizes at every nonlinear iteration (a
// state-dependent viscosity, no `refactorize`), one solve per factorization, takes mumps by
// default: MUMPS's dense fronts on OpenBLAS factorize such systems faster than ldlt, on the
// sliding block from about 8000 unknowns (20% less CPU at 1.1e4, half at 2.4e4), but on
// lituyaBay at 8 m (1.1-1.9e4 unknowns, a long shallow reservoir, small fronts) its
// factorizations were no cheaper (27.4 against 26.1 ms) and its solves 3.5 times dearer:
// 553 s against 455-505 s. So the switch is where the block's gain is large, 2e4; at 4 m
// (4.3e4 unknowns) lituyaBay's factorizations are half ldlt's (benchmarks/scaling/README.md,
// "MUMPS by default").
extern const int mumpsDefaultFromUnknowns;  // StepSettings.cpp
// From this many unknowns a scene that keeps a factorization across iterations (water:
// refactorize whenSlow, about 9 solves per factorization) takes mumps by default: its
// solves cost 1.6-1.8 times ldlt's, so it needs the larger systems where its factorizations
// are 2.5 times cheaper: damBreak a/64 (2.7-4.5e4 unknowns) 18% faster, a/48 (1.4-2.5e4) 5%,
// a/32 6% slower; lituyaBay at 4 m by its factorization and solve times about 10%.
extern const int mumpsChordDefaultFromUnknowns;  // StepSettings.cpp

// The linear solver of a step solver: the one pfemSolution names; else klu for the
// unsymmetric system; else, with OpenBLAS, ldlt below and mumps from
// mumpsDefaultFromUnknowns (a factorization per iteration: a state-dependent viscosity with
// no `refactorize`, or everyIteration) or mumpsChordDefaultFromUnknowns (everyStep,
// whenSlow: several solves per factorization); with the reference BLAS, with which MUMPS
// is slower than ldlt at every measured size, ldlt. The reason says which rule chose.
LinearSolverChoice chooseLinearSolver(const StepSettings& settings, bool stateDependentViscosity,
                                      bool openBlas);

}  // namespace pfem
