#include "solve/LinearSolver.hpp"

#include <amd.h>
#include <klu.h>
#include <umfpack.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "core/Stopwatch.hpp"

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace pfem {

namespace {

constexpr std::array<std::pair<LinearSolverType, std::string_view>, 4> solverNames{{
    {LinearSolverType::sparseLU, "sparseLU"},
    {LinearSolverType::umfpack, "umfpack"},
    {LinearSolverType::klu, "klu"},
    {LinearSolverType::ldlt, "ldlt"},
}};

using SparseMatrix = LinearSolver::SparseMatrix;

// Each remesh frees the factors of the old pattern and allocates those of the new one (MBs
// at damBreak sizes). glibc would return such blocks to the system and fault the pages back
// in at once, which made KLU's first factorization after a remesh about twice as slow
// (benchmarks/linearSolvers/README.md; the mesher's allocations gain as much). Keep freed
// memory in the process for reuse instead. Process-wide, set once, whatever the solver.
void keepFreedMemoryForReuse() {
#ifdef __GLIBC__
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    return true;
  }();
  (void)done;
#endif
}

void requireCompressedSquare(const SparseMatrix& matrix) {
  if (!matrix.isCompressed() || matrix.rows() != matrix.cols())
    throw std::logic_error("LinearSolver: expected a compressed square matrix");
}

class SparseLUSolver final : public LinearSolver {
 public:
  void analyzePattern(const SparseMatrix& matrix) override {
    requireCompressedSquare(matrix);
    lu_.analyzePattern(matrix);
  }
  bool factorize(const SparseMatrix& matrix) override {
    lu_.factorize(matrix);
    if (lu_.info() != Eigen::Success) {
      failure_ = "SparseLU: " + lu_.lastErrorMessage();
      return false;
    }
    return true;
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override { x = lu_.solve(b); }
  LinearSolverType type() const override { return LinearSolverType::sparseLU; }

 private:
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
};

class UmfpackSolver final : public LinearSolver {
 public:
  UmfpackSolver() {
    umfpack_di_defaults(control_.data());
    // Iterative refinement costs one residual and one extra solve per step; the
    // factorization of these systems is accurate to ~1e-13 without it (test_LinearSolver).
    control_[UMFPACK_IRSTEP] = 0;
  }
  ~UmfpackSolver() override { release(); }

  void analyzePattern(const SparseMatrix& matrix) override {
    requireCompressedSquare(matrix);
    release();
    n_ = static_cast<int>(matrix.rows());
    const int status =
        umfpack_di_symbolic(n_, n_, matrix.outerIndexPtr(), matrix.innerIndexPtr(),
                            matrix.valuePtr(), &symbolic_, control_.data(), info_.data());
    if (status != UMFPACK_OK)
      throw std::runtime_error("UMFPACK symbolic analysis failed, status " +
                               std::to_string(status));
    intWork_.resize(n_);
    work_.resize(n_);
  }
  bool factorize(const SparseMatrix& matrix) override {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    const int status =
        umfpack_di_numeric(matrix.outerIndexPtr(), matrix.innerIndexPtr(), matrix.valuePtr(),
                           symbolic_, &numeric_, control_.data(), info_.data());
    if (status != UMFPACK_OK) {
      failure_ = status == UMFPACK_WARNING_singular_matrix
                     ? "UMFPACK: singular matrix"
                     : "UMFPACK numeric factorization failed, status " + std::to_string(status);
      return false;
    }
    matrix_ = &matrix;
    return true;
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override {
    if (x.data() == b.data()) {
      rhsCopy_ = b;
      solveInto(rhsCopy_, x);
    } else {
      x.resize(b.size());
      solveInto(b, x);
    }
  }
  LinearSolverType type() const override { return LinearSolverType::umfpack; }

 private:
  void solveInto(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) {
    umfpack_di_wsolve(UMFPACK_A, matrix_->outerIndexPtr(), matrix_->innerIndexPtr(),
                      matrix_->valuePtr(), x.data(), b.data(), numeric_, control_.data(),
                      info_.data(), intWork_.data(), work_.data());
  }
  void release() {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  }
  std::array<double, UMFPACK_CONTROL> control_{};
  std::array<double, UMFPACK_INFO> info_{};
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  const SparseMatrix* matrix_ = nullptr;
  int n_ = 0;
  std::vector<int> intWork_;
  std::vector<double> work_;
  Eigen::VectorXd rhsCopy_;
};

class KluSolver final : public LinearSolver {
 public:
  KluSolver() { klu_defaults(&common_); }
  ~KluSolver() override { release(); }

  void analyzePattern(const SparseMatrix& matrix) override {
    requireCompressedSquare(matrix);
    release();
    n_ = static_cast<int>(matrix.rows());
    symbolic_ = klu_analyze(n_, const_cast<int*>(matrix.outerIndexPtr()),
                            const_cast<int*>(matrix.innerIndexPtr()), &common_);
    if (!symbolic_)
      throw std::runtime_error("KLU symbolic analysis failed, status " +
                               std::to_string(common_.status));
  }
  bool factorize(const SparseMatrix& matrix) override {
    int* Ap = const_cast<int*>(matrix.outerIndexPtr());
    int* Ai = const_cast<int*>(matrix.innerIndexPtr());
    double* Ax = const_cast<double*>(matrix.valuePtr());
    if (numeric_) {
      // Same pattern, slowly changing values (one remesh to the next): keep the pivot
      // order of the last pivoting factorization unless the pivots have degraded, as
      // measured by the reciprocal condition estimate min|u_ii|/max|u_ii|.
      if (klu_refactor(Ap, Ai, Ax, symbolic_, numeric_, &common_) &&
          klu_rcond(symbolic_, numeric_, &common_) && common_.rcond > 1e-3 * pivotedRcond_)
        return true;
      klu_free_numeric(&numeric_, &common_);
    }
    numeric_ = klu_factor(Ap, Ai, Ax, symbolic_, &common_);
    if (!numeric_ || common_.status != KLU_OK) {
      failure_ = common_.status == KLU_SINGULAR
                     ? "KLU: singular matrix"
                     : "KLU factorization failed, status " + std::to_string(common_.status);
      if (numeric_) klu_free_numeric(&numeric_, &common_);
      return false;
    }
    klu_rcond(symbolic_, numeric_, &common_);
    pivotedRcond_ = common_.rcond;
    return true;
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override {
    if (x.data() != b.data()) x = b;
    klu_solve(symbolic_, numeric_, n_, 1, x.data(), &common_);
  }
  LinearSolverType type() const override { return LinearSolverType::klu; }

 private:
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  }
  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  double pivotedRcond_ = 0.0;
  int n_ = 0;
};

// The symmetric permutation B = P A P^T of a matrix with a symmetric pattern, ordered by
// SuiteSparse AMD. B is built once per pattern, with sorted rows; gather() then copies the
// values of A into it at each factorization. Eigen's own AMD path (SimplicialLDLT with
// AMDOrdering) symmetrized and permuted the whole matrix at every analysis and permuted it
// again at every factorization, a noticeable share of a damBreak run. (AMD on the node
// graph, a ninth of this one, was tried: its fill made the factorizations dearer, the more
// so the finer the case; benchmarks/linearSolvers/README.md.)
class AmdPermutation {
 public:
  void analyze(const SparseMatrix& A) {
    const int n = static_cast<int>(A.cols());
    const int* Ap = A.outerIndexPtr();
    const int* Ai = A.innerIndexPtr();
    // AMD on the whole pattern (it is symmetric, with sorted rows, as amd_order wants).
    order_.resize(n);  // new index k <- old index order_[k]
    std::vector<int> inverse(n);
    if (n > 0 && amd_order(n, Ap, Ai, order_.data(), nullptr, nullptr) < AMD_OK)
      throw std::runtime_error("LinearSolver: AMD ordering failed");
    for (int k = 0; k < n; ++k) inverse[order_[k]] = k;

    // B's pattern with sorted rows: count the entries of each new row, then fill the new
    // columns in order of their new rows (a transposition by counting, twice over).
    const int nonZeros = Ap[n];
    std::vector<int> rowStart(n + 1, 0);
    for (int c = 0; c < n; ++c)
      for (int q = Ap[c]; q < Ap[c + 1]; ++q) ++rowStart[inverse[Ai[q]] + 1];
    for (int r = 0; r < n; ++r) rowStart[r + 1] += rowStart[r];
    // By new rows: (new column, value index), new columns ascending within a row.
    std::vector<int> byRowColumn(nonZeros), byRowValue(nonZeros),
        fill(rowStart.begin(), rowStart.end() - 1);
    for (int j = 0; j < n; ++j) {
      const int c = order_[j];
      for (int q = Ap[c]; q < Ap[c + 1]; ++q) {
        const int r = inverse[Ai[q]];
        byRowColumn[fill[r]] = j;
        byRowValue[fill[r]++] = q;
      }
    }
    // The pattern is symmetric: row r of B lists the rows of column r, ascending.
    permuted_.resize(n, n);
    permuted_.resizeNonZeros(nonZeros);
    std::copy(rowStart.begin(), rowStart.end(), permuted_.outerIndexPtr());
    std::copy(byRowColumn.begin(), byRowColumn.end(), permuted_.innerIndexPtr());
    // B(j, r) = A(order_[j], order_[r]), stored at entry (j, r) of column r; the value found
    // by rows is A(order_[r], order_[j]), equal for the symmetric matrices this is for.
    gather_ = std::move(byRowValue);
  }
  // B's pattern (its values are those of the last gather(), or none yet).
  const SparseMatrix& permutedPattern() const { return permuted_; }
  const SparseMatrix& gather(const SparseMatrix& A) {
    const double* from = A.valuePtr();
    double* to = permuted_.valuePtr();
    for (std::size_t q = 0; q < gather_.size(); ++q) to[q] = from[gather_[q]];
    return permuted_;
  }
  void toPermuted(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& Pb) const {
    Pb.resize(b.size());
    for (Eigen::Index k = 0; k < b.size(); ++k) Pb[k] = b[order_[k]];
  }
  void fromPermuted(const Eigen::VectorXd& y, Eigen::VectorXd& x) const {
    x.resize(y.size());
    for (Eigen::Index k = 0; k < y.size(); ++k) x[order_[k]] = y[k];
  }

 private:
  std::vector<int> order_, gather_;
  SparseMatrix permuted_;
};

// SimplicialLDLT that analyses a matrix already in its final order. Eigen 3.4's own
// analyzePattern() recognises NaturalOrdering only with Eigen::Index indices; with int indices
// it copies the matrix twice (a full symmetric pattern for the ordering, then the upper
// triangle), which was a fifth of each analysis on damBreak (perf).
class PreorderedLdlt
    : public Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>> {
 public:
  void analyzePreordered(const SparseMatrix& upper) {
    m_P.resize(0);
    m_Pinv.resize(0);
    analyzePattern_preordered(upper, true);
  }
};

// Eigen SimplicialLDLT for the symmetric step system (includeInertia no, divergence at the
// end of the step) on the matrix permuted by AmdPermutation: lumped mass and
// viscosity (positive definite) on the velocities, -tau times a Laplacian (negative
// definite, with p = 0 on the free surface) on the pressures. Such a symmetric
// quasi-definite matrix has an LDL^T factorization for every symmetric ordering, with the
// sign of each pivot that of its block (Vanderbei, SIAM J. Optim. 5, 1995), so no pivoting
// is needed. A pivot whose sign or size says otherwise (a pressure island with no
// free-surface node, a matrix that is not quasi-definite) hands the matrix to KLU, which
// pivots. Only the upper triangle is read: StepSettings allows this solver only where the
// matrix is symmetric.
class LdltSolver final : public LinearSolver {
 public:
  void analyzePattern(const SparseMatrix& matrix) override {
    requireCompressedSquare(matrix);
    ordering_.analyze(matrix);
    ldlt_.analyzePreordered(ordering_.permutedPattern());  // the elimination tree: no values
    fallbackAnalysed_ = false;
  }
  bool factorize(const SparseMatrix& matrix) override {
    const SparseMatrix& permuted = ordering_.gather(matrix);
    ldlt_.factorize(permuted);
    if (ldlt_.info() == Eigen::Success && pivotsAgreeWithBlocks(permuted)) {
      usingFallback_ = false;
      return true;
    }
    if (!fallback_) fallback_ = std::make_unique<KluSolver>();
    if (!fallbackAnalysed_) {
      fallback_->analyzePattern(matrix);
      fallbackAnalysed_ = true;
    }
    ++fallbacks_;
    usingFallback_ = fallback_->factorize(matrix);
    if (!usingFallback_) failure_ = fallback_->failure();
    return usingFallback_;
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override {
    if (usingFallback_) {
      fallback_->solve(b, x);
      return;
    }
    ordering_.toPermuted(b, work_);
    solution_ = ldlt_.solve(work_);
    ordering_.fromPermuted(solution_, x);
  }
  LinearSolverType type() const override { return LinearSolverType::ldlt; }
  long fallbacks() const override { return fallbacks_; }

 private:
  // D_k has the sign of the diagonal entry B_kk and is not negligible against it.
  bool pivotsAgreeWithBlocks(const SparseMatrix& permuted) {
    const auto& pivots = ldlt_.vectorD();
    for (Eigen::Index k = 0; k < pivots.size(); ++k) {
      const double diagonal = permuted.coeff(k, k);
      if (!(pivots[k] * diagonal > 0) || !(std::abs(pivots[k]) > 1e-12 * std::abs(diagonal)))
        return false;
    }
    return true;
  }
  AmdPermutation ordering_;
  PreorderedLdlt ldlt_;
  Eigen::VectorXd work_, solution_;
  std::unique_ptr<KluSolver> fallback_;
  bool fallbackAnalysed_ = false, usingFallback_ = false;
  long fallbacks_ = 0;
};

// The process's totals behind linearSolverTimes(). The step solver calls its linear solver
// from one thread; the sums are atomic only so that a solver used elsewhere (a second run in
// one process, a test) cannot make them torn.
struct TimeTotals {
  std::atomic<double> analysisSeconds{0}, factorizationSeconds{0}, solveSeconds{0};
  std::atomic<long> analyses{0}, factorizations{0}, solves{0};
};
TimeTotals& timeTotals() {
  static TimeTotals totals;
  return totals;
}

// Forwards every call to the solver it owns and adds the call's wall time to timeTotals().
class TimedSolver final : public LinearSolver {
 public:
  explicit TimedSolver(std::unique_ptr<LinearSolver> inner) : inner_(std::move(inner)) {}
  void analyzePattern(const SparseMatrix& matrix) override {
    const Stopwatch clock;
    inner_->analyzePattern(matrix);
    timeTotals().analysisSeconds += clock.seconds();
    ++timeTotals().analyses;
  }
  bool factorize(const SparseMatrix& matrix) override {
    const Stopwatch clock;
    const bool ok = inner_->factorize(matrix);
    timeTotals().factorizationSeconds += clock.seconds();
    ++timeTotals().factorizations;
    failure_ = inner_->failure();
    return ok;
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override {
    const Stopwatch clock;
    inner_->solve(b, x);
    timeTotals().solveSeconds += clock.seconds();
    ++timeTotals().solves;
  }
  LinearSolverType type() const override { return inner_->type(); }
  long fallbacks() const override { return inner_->fallbacks(); }

 private:
  std::unique_ptr<LinearSolver> inner_;
};

std::unique_ptr<LinearSolver> makeUntimedLinearSolver(LinearSolverType type) {
  switch (type) {
    case LinearSolverType::sparseLU:
      return std::make_unique<SparseLUSolver>();
    case LinearSolverType::umfpack:
      return std::make_unique<UmfpackSolver>();
    case LinearSolverType::klu:
      return std::make_unique<KluSolver>();
    case LinearSolverType::ldlt:
      return std::make_unique<LdltSolver>();
  }
  throw std::logic_error("makeLinearSolver: unknown type");
}

}  // namespace

LinearSolverTimes linearSolverTimes() {
  const TimeTotals& t = timeTotals();
  return {t.analysisSeconds.load(), t.factorizationSeconds.load(), t.solveSeconds.load(),
          t.analyses.load(),        t.factorizations.load(),       t.solves.load()};
}

std::string_view linearSolverName(LinearSolverType type) {
  for (const auto& [t, name] : solverNames)
    if (t == type) return name;
  return "unknown";
}

std::optional<LinearSolverType> linearSolverFromName(std::string_view name) {
  for (const auto& [t, n] : solverNames)
    if (n == name) return t;
  return std::nullopt;
}

std::vector<std::string> linearSolverNames() {
  std::vector<std::string> names;
  for (const auto& entry : solverNames) names.emplace_back(entry.second);
  return names;
}

std::unique_ptr<LinearSolver> makeLinearSolver(LinearSolverType type) {
  keepFreedMemoryForReuse();
  return std::make_unique<TimedSolver>(makeUntimedLinearSolver(type));
}

}  // namespace pfem
