#pragma once
// Sparse direct solvers for the monolithic step system (doc/theory.md, "The fixed-point
// map").
// The pattern is fixed between remeshes: analyzePattern() (ordering, symbolic analysis) runs
// once per mesh and factorize() (numeric only) once per nonlinear iteration. SuiteSparse
// stays inside LinearSolver.cpp; measurements in benchmarks/linearSolvers/README.md.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pfem {

enum class LinearSolverType {
  sparseLU,  // Eigen SparseLU, COLAMD ordering (no external library)
  umfpack,   // SuiteSparse UMFPACK (multifrontal LU), symbolic analysis kept
  klu,       // SuiteSparse KLU: full pivoting factorization after each analysis, then
             // klu_refactor (same pivots) while the pivots stay good
  ldlt,      // Eigen SimplicialLDLT (AMD) for the symmetric quasi-definite system of
             // includeInertia no; KLU for a matrix whose pivots need pivoting
  mumps,     // sequential MUMPS: multifrontal LDL^T (dense fronts on BLAS) without pivoting
             // for the same symmetric quasi-definite system; KLU when the inertia is wrong
};

std::string_view linearSolverName(LinearSolverType type);
std::optional<LinearSolverType> linearSolverFromName(std::string_view name);
std::vector<std::string> linearSolverNames();

class LinearSolver {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  virtual ~LinearSolver() = default;

  // Ordering and symbolic analysis of a (compressed) square pattern.
  virtual void analyzePattern(const SparseMatrix& matrix) = 0;
  // Numeric factorization of a matrix with the pattern analysed last. False when the matrix
  // is singular (or the factorization failed); failure() then says why.
  virtual bool factorize(const SparseMatrix& matrix) = 0;
  // x = A^-1 b with the last factorization. `x` may alias `b`.
  virtual void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) = 0;

  virtual LinearSolverType type() const = 0;
  const std::string& failure() const { return failure_; }
  // Factorizations that a solver without pivoting handed to a pivoting one.
  virtual long fallbacks() const { return 0; }

 protected:
  std::string failure_;
};

// The solver makeLinearSolver returns times its own calls (a clock read per call, nothing
// else: the numbers it computes are the same), so that a run's summary can split "linear
// solve" into analysis, factorization and solves without the step solver reporting them.
std::unique_ptr<LinearSolver> makeLinearSolver(LinearSolverType type);

// What a step solver factorizes with: `type`, or, when mumpsFromUnknowns > 0, `type` for
// systems of fewer unknowns and mumps from that many on, chosen again at each
// analyzePattern (once per mesh, so a run restarted from a time folder chooses as the
// straight run did). `reason` is the one line the solver's log prints about it.
struct LinearSolverChoice {
  LinearSolverType type = LinearSolverType::ldlt;
  int mumpsFromUnknowns = 0;
  std::string reason;
};
// Timed as makeLinearSolver's; type() is the solver of the pattern analysed last.
std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverChoice& choice);
// "mumps from N unknowns, ldlt below" or the type's name.
std::string linearSolverDescription(const LinearSolverChoice& choice);

// Whether the process's BLAS (libblas.so.3, which MUMPS calls) is OpenBLAS, as Debian's
// alternatives select it (libopenblas0-serial installed), rather than the reference BLAS,
// with which MUMPS is slower than ldlt (benchmarks/scaling/README.md).
bool openBlasLoaded();

// The solvers keep freed memory in the process (glibc's mmap and trim thresholds raised on
// the first makeLinearSolver): a remesh frees the old pattern's factors and the next
// allocates the new one's, and faulting the pages back in made a factorization after a
// remesh up to twice as slow. Over a long run the freed fragments pile up in the resident
// memory, though (a 2000-step sloshing run held 96 MiB for 13.5 MiB in use): this hands the
// heap's free pages back to the system (malloc_trim), for the time loop to call now and
// then. No effect on any computed value.
void returnFreedMemory();

// MUMPS's controls, for the benchmark of its orderings, pivoting and scaling
// (benchmarks/linearSolvers); makeLinearSolver(LinearSolverType::mumps) uses the defaults.
struct MumpsOptions {
  // ICNTL(7). Debian's sequential MUMPS has no METIS built in: `metis` computes METIS's
  // nested dissection through CHOLMOD and hands it to MUMPS as a user ordering.
  enum class Ordering { amd, amf, scotch, pord, qamd, metis };
  Ordering ordering = Ordering::amf;
  // CNTL(1): 0 is no numerical pivoting (a quasi-definite matrix needs none; a wrong
  // inertia then hands the matrix to KLU); MUMPS's default 0.01 is threshold pivoting.
  double pivotThreshold = 0.0;
  bool scaling = false;  // ICNTL(8): 77 (MUMPS chooses a scaling) or 0 (none)
};
// Timed as makeLinearSolver's (type() is mumps).
std::unique_ptr<LinearSolver> makeMumpsSolver(const MumpsOptions& options);

// Wall seconds and calls of every solver that makeLinearSolver made in this process, since
// its start: analyzePattern (ordering and symbolic analysis), factorize (numeric, including
// a fallback's own analysis and factorization), solve. For the summary of a run
// (post/RunStatistics); read from the thread that solves.
struct LinearSolverTimes {
  double analysisSeconds = 0, factorizationSeconds = 0, solveSeconds = 0;
  long analyses = 0, factorizations = 0, solves = 0;
  long mumpsAnalyses = 0;  // the analyses that went to mumps (a size-switched choice's too)
  long largestSystem = 0;  // unknowns of the largest pattern analysed
};
LinearSolverTimes linearSolverTimes();

}  // namespace pfem
