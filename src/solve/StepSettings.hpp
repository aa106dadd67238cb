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
//   }
//   linear        { solver klu; }               // sparseLU | umfpack | klu
//   stabilization { tauFactor 1; includeInertia yes; }
//
// Every sub-dictionary and key is optional; the defaults are the values above.
#include "io/Dictionary.hpp"
#include "solve/LinearSolver.hpp"

namespace pfem {

enum class NonlinearSolverType { fixedPoint, anderson };

struct StepSettings {
  NonlinearSolverType nonlinearSolver = NonlinearSolverType::anderson;
  double tolerance = 1e-6;
  int maxIterations = 20;
  int andersonDepth = 3;
  // KLU with pivot reuse is the fastest on damBreak-sized systems and as accurate as the
  // others (benchmarks/linearSolvers/README.md).
  LinearSolverType linearSolver = LinearSolverType::klu;
  double tauFactor = 1.0;
  bool includeInertia = true;

  // Reads the `nonlinear`, `linear` and `stabilization` sub-dictionaries of pfemSolution
  // (checkKeys on those only). InputError, with the key path, on a bad value.
  static StepSettings read(const Dictionary& pfemSolution);
};

}  // namespace pfem
