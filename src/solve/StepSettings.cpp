#include "solve/StepSettings.hpp"

#include <cmath>

#include "io/NameTable.hpp"

namespace pfem {

namespace {

// A word from a fixed set; InputError naming the choices (and the nearest one).
std::string choice(const Dictionary& dict, const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed) {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const std::string& word : allowed) entries.emplace_back(word, word);
  const Entry* entry = dict.findEntry(key);
  return entry ? NameTable<std::string>(key, entries).select(*entry, entry->as<std::string>())
               : fallback;
}

}  // namespace

StepSettings StepSettings::read(const Dictionary& pfemSolution) {
  StepSettings s;
  if (const Dictionary* d = pfemSolution.findDict("nonlinear")) {
    d->checkKeys(
        {"solver", "tolerance", "maxIterations", "andersonDepth", "refactorize", "lawPressure"});
    s.nonlinearSolver = choice(*d, "solver", "anderson", {"fixedPoint", "anderson"}) == "fixedPoint"
                            ? NonlinearSolverType::fixedPoint
                            : NonlinearSolverType::anderson;
    s.tolerance = d->getOrDefault<double>("tolerance", s.tolerance);
    if (!(s.tolerance > 0) || !std::isfinite(s.tolerance))
      d->error("tolerance", "expected a positive tolerance on the scaled update, found " +
                                std::to_string(s.tolerance));
    s.maxIterations = d->getOrDefault<int>("maxIterations", s.maxIterations);
    if (s.maxIterations < 1)
      d->error("maxIterations",
               "expected a whole number >= 1, found " + std::to_string(s.maxIterations));
    s.andersonDepth = d->getOrDefault<int>("andersonDepth", s.andersonDepth);
    if (s.andersonDepth < 1)
      d->error("andersonDepth",
               "expected a whole number >= 1, found " + std::to_string(s.andersonDepth));
    const std::string when =
        choice(*d, "refactorize", "whenSlow",
               {"everyIteration", "untilNearlyConverged", "everyStep", "whenSlow"});
    s.refactorizeGiven = d->found("refactorize");
    s.refactorize = when == "everyIteration"         ? Refactorization::everyIteration
                    : when == "untilNearlyConverged" ? Refactorization::untilNearlyConverged
                    : when == "everyStep"            ? Refactorization::everyStep
                                                     : Refactorization::whenSlow;
    s.lawPressure =
        choice(*d, "lawPressure", "startOfStep", {"startOfStep", "iterate"}) == "iterate"
            ? LawPressure::iterate
            : LawPressure::startOfStep;
  }
  if (const Dictionary* d = pfemSolution.findDict("stabilization")) {
    d->checkKeys({"tauFactor", "includeInertia"});
    s.includeInertia = d->getOrDefault<bool>("includeInertia", s.includeInertia);
    s.tauFactor = d->getOrDefault<double>("tauFactor", s.tauFactor);
    if (!(s.tauFactor > 0) || !std::isfinite(s.tauFactor))
      d->error("tauFactor", "expected a positive factor, found " + std::to_string(s.tauFactor));
    // With the inertia term, tau rho/dt reaches tauFactor/2: at 1 it cancels the
    // divergence constraint (see fem/P1Element.hpp).
    if (s.includeInertia && s.tauFactor >= 2)
      d->error("tauFactor", "expected a factor below 2 with includeInertia yes, found " +
                                std::to_string(s.tauFactor));
  }
  if (const Dictionary* d = pfemSolution.findDict("continuity")) {
    d->checkKeys({"divergenceAt"});
    s.midpointDivergence =
        choice(*d, "divergenceAt", std::string(s.midpointDivergence ? "midpoint" : "end"),
               {"end", "midpoint"}) == "midpoint";
  }
  // The linear solver last: its default and its check depend on the symmetry.
  const Dictionary* linear = pfemSolution.findDict("linear");
  if (linear) linear->checkKeys({"solver"});
  const Entry* named = linear ? linear->findEntry("solver") : nullptr;
  if (!named) {
    s.linearSolver = s.defaultLinearSolver();
  } else {
    s.linearSolverGiven = true;
    const std::string name = choice(*linear, "solver", "ldlt", linearSolverNames());
    s.linearSolver = *linearSolverFromName(name);
    const bool readsUpperTriangle =
        s.linearSolver == LinearSolverType::ldlt || s.linearSolver == LinearSolverType::mumps;
    if (readsUpperTriangle && !s.symmetricSystem())
      named->error("solver " + name +
                   " needs a symmetric matrix: stabilization { includeInertia no; } "
                   "and continuity { divergenceAt end; }; use klu (or umfpack, sparseLU) here");
  }
  return s;
}

const int mumpsDefaultFromUnknowns = 20000;
const int mumpsChordDefaultFromUnknowns = 30000;

LinearSolverChoice chooseLinearSolver(const StepSettings& settings, bool stateDependentViscosity,
                                      bool openBlas) {
  LinearSolverChoice c;
  c.type = settings.linearSolver;
  const std::string name(linearSolverName(c.type));
  const Refactorization when = settings.refactorizationFor(stateDependentViscosity);
  const std::string scene =
      stateDependentViscosity ? "a state-dependent viscosity" : "constant viscosities";
  const bool perIteration = settings.factorizesPerIteration(stateDependentViscosity);
  const std::string perFactorization =
      perIteration ? " (a factorization per iteration)"
                   : " (refactorize " +
                         std::string(when == Refactorization::whenSlow ? "whenSlow" : "everyStep") +
                         ": several solves per factorization)";
  // A solver set in code (a test, a benchmark) other than read()'s default counts as given.
  if (settings.linearSolverGiven || c.type != settings.defaultLinearSolver()) {
    c.reason = "system/pfemSolution's linear { solver " + name + "; }";
  } else if (!settings.symmetricSystem()) {
    c.reason =
        "the default for the unsymmetric system (includeInertia yes or divergenceAt midpoint)";
  } else if (!openBlas) {
    c.reason = "the default for " + scene +
               " without OpenBLAS (mumps would be slower with the reference BLAS; install "
               "libopenblas0-serial)";
  } else {
    c.mumpsFromUnknowns = perIteration ? mumpsDefaultFromUnknowns : mumpsChordDefaultFromUnknowns;
    c.reason = "the default for " + scene + " with OpenBLAS" + perFactorization;
  }
  return c;
}

}  // namespace pfem
