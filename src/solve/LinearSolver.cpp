#include "solve/LinearSolver.hpp"

#include <amd.h>
#include <cholmod.h>
#include <dlfcn.h>
#include <dmumps_c.h>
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

constexpr std::array<std::pair<LinearSolverType, std::string_view>, 5> solverNames{{
    {LinearSolverType::sparseLU, "sparseLU"},
    {LinearSolverType::umfpack, "umfpack"},
    {LinearSolverType::klu, "klu"},
    {LinearSolverType::ldlt, "ldlt"},
    {LinearSolverType::mumps, "mumps"},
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

}  // namespace

void returnFreedMemory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

namespace {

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

// The pivoting solver that a solver without pivoting (ldlt, mumps) hands a matrix to when its
// factorization's inertia or pivots say the matrix is not quasi-definite: KLU, analysed once
// per pattern on first use, and counted.
class KluFallback {
 public:
  void patternChanged() { analysed_ = false; }
  // Factorizes `matrix` with KLU and uses it for the solves until reset() (false, and the
  // reason in `failure`, when KLU fails too).
  bool factorize(const LinearSolver::SparseMatrix& matrix, std::string& failure) {
    if (!solver_) solver_ = std::make_unique<KluSolver>();
    if (!analysed_) {
      solver_->analyzePattern(matrix);
      analysed_ = true;
    }
    ++count_;
    inUse_ = solver_->factorize(matrix);
    if (!inUse_) failure = solver_->failure();
    return inUse_;
  }
  void reset() { inUse_ = false; }  // the solver's own factorization succeeded
  bool inUse() const { return inUse_; }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) { solver_->solve(b, x); }
  long count() const { return count_; }

 private:
  std::unique_ptr<KluSolver> solver_;
  bool analysed_ = false, inUse_ = false;
  long count_ = 0;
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
    fallback_.patternChanged();
  }
  bool factorize(const SparseMatrix& matrix) override {
    const SparseMatrix& permuted = ordering_.gather(matrix);
    ldlt_.factorize(permuted);
    if (ldlt_.info() == Eigen::Success && pivotsAgreeWithBlocks(permuted)) {
      fallback_.reset();
      return true;
    }
    return fallback_.factorize(matrix, failure_);
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override {
    if (fallback_.inUse()) {
      fallback_.solve(b, x);
      return;
    }
    ordering_.toPermuted(b, work_);
    solution_ = ldlt_.solve(work_);
    ordering_.fromPermuted(solution_, x);
  }
  LinearSolverType type() const override { return LinearSolverType::ldlt; }
  long fallbacks() const override { return fallback_.count(); }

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
  KluFallback fallback_;
};

// METIS nested dissection of a symmetric pattern through CHOLMOD (Debian's sequential MUMPS
// is built without METIS, CHOLMOD with it), as MUMPS's PERM_IN: position (1-based) of each
// unknown in the pivot order.
std::vector<MUMPS_INT> metisPivotPositions(const SparseMatrix& matrix) {
  const int n = static_cast<int>(matrix.rows());
  cholmod_common common;
  cholmod_start(&common);
  common.print = 0;
  cholmod_sparse pattern{};
  pattern.nrow = pattern.ncol = n;
  pattern.nzmax = matrix.nonZeros();
  pattern.p = const_cast<int*>(matrix.outerIndexPtr());
  pattern.i = const_cast<int*>(matrix.innerIndexPtr());
  pattern.stype = 1;  // the upper triangle is read: the pattern is symmetric
  pattern.itype = CHOLMOD_INT;
  pattern.xtype = CHOLMOD_PATTERN;
  pattern.dtype = CHOLMOD_DOUBLE;
  pattern.sorted = 1;
  pattern.packed = 1;
  std::vector<int> order(n);  // order[k]: the unknown eliminated k-th
  const int ok = cholmod_metis(&pattern, nullptr, 0, 1, order.data(), &common);
  cholmod_finish(&common);
  if (!ok) throw std::runtime_error("LinearSolver: METIS ordering (CHOLMOD) failed");
  std::vector<MUMPS_INT> position(n);
  for (int k = 0; k < n; ++k) position[order[k]] = k + 1;
  return position;
}

// Sequential MUMPS (Amestoy et al., SIAM J. Matrix Anal. Appl. 23, 2001) on the symmetric
// quasi-definite step system: a multifrontal LDL^T whose dense frontal matrices go through
// BLAS 3, where Eigen's simplicial LDL^T works column by column at memory speed (60-81% of a
// step at 1e4-1e5 unknowns, benchmarks/scaling/README.md). SYM = 2 (general symmetric); with
// CNTL(1) = 0 it does not pivot, which a quasi-definite matrix allows in any symmetric
// ordering (LdltSolver). Such a matrix has as many negative pivots as negative diagonal
// entries (its inertia is that of its two blocks, Sylvester), and MUMPS counts them
// (INFOG(12)): a count that differs, a zero diagonal entry or a failed factorization hands the
// matrix to KLU, which pivots, as LdltSolver does. Analysis (ordering, symbolic
// factorization) once per pattern, numeric factorization per call. Only the upper triangle
// is passed: SYM = 2 sums the entries it is given, so both triangles would count twice.
class MumpsSolver final : public LinearSolver {
 public:
  explicit MumpsSolver(const MumpsOptions& options)
      : options_(options), mumps_(std::make_unique<DMUMPS_STRUC_C>()) {
    *mumps_ = {};
    mumps_->sym = 2;
    mumps_->par = 1;                 // the host works (there is only the host)
    mumps_->comm_fortran = -987654;  // MUMPS's USE_COMM_WORLD, a stub in libmpiseq
    run(-1);
    if (mumps_->infog[0] < 0)
      throw std::runtime_error("MUMPS initialization failed, INFOG(1) = " +
                               std::to_string(mumps_->infog[0]));
    initialized_ = true;
    // Silent: no error, warning, diagnostic or statistics output (MUMPS writes to Fortran
    // unit 6, the process's stdout, which the solver's log is).
    icntl(1) = -1;
    icntl(2) = -1;
    icntl(3) = -1;
    icntl(4) = 0;
    // The ordering depends on the pattern only, so that one analysis serves every
    // factorization of a mesh: no permutation to a zero-free diagonal from the values
    // (ICNTL(6)), no compressed 2x2 ordering (ICNTL(12)).
    icntl(6) = 0;
    icntl(12) = 1;
    using Ordering = MumpsOptions::Ordering;
    switch (options_.ordering) {
      case Ordering::amd:
        icntl(7) = 0;
        break;
      case Ordering::amf:
        icntl(7) = 2;
        break;
      case Ordering::scotch:
        icntl(7) = 3;
        break;
      case Ordering::pord:
        icntl(7) = 4;
        break;
      case Ordering::qamd:
        icntl(7) = 6;
        break;
      case Ordering::metis:
        icntl(7) = 1;
        break;  // PERM_IN
    }
    icntl(8) = options_.scaling ? 77 : 0;
    cntl(1) = options_.pivotThreshold;
  }
  ~MumpsSolver() override {
    if (initialized_) run(-2);
  }

  void analyzePattern(const SparseMatrix& matrix) override {
    requireCompressedSquare(matrix);
    const int n = static_cast<int>(matrix.rows());
    const int* Ap = matrix.outerIndexPtr();
    const int* Ai = matrix.innerIndexPtr();
    rows_.clear();
    columns_.clear();
    upperEntries_.clear();
    diagonalEntries_.assign(n, -1);
    for (int c = 0; c < n; ++c)
      for (int q = Ap[c]; q < Ap[c + 1]; ++q) {
        if (Ai[q] > c) continue;
        if (Ai[q] == c) diagonalEntries_[c] = q;
        rows_.push_back(Ai[q] + 1);  // MUMPS counts from 1
        columns_.push_back(c + 1);
        upperEntries_.push_back(q);
      }
    values_.resize(upperEntries_.size());
    mumps_->n = n;
    mumps_->nnz = static_cast<MUMPS_INT8>(rows_.size());
    mumps_->irn = rows_.data();
    mumps_->jcn = columns_.data();
    mumps_->a = values_.data();
    if (options_.ordering == MumpsOptions::Ordering::metis) {
      pivotPositions_ = n > 0 ? metisPivotPositions(matrix) : std::vector<MUMPS_INT>{};
      mumps_->perm_in = pivotPositions_.data();
    }
    run(1);
    if (mumps_->infog[0] < 0)
      throw std::runtime_error(
          "MUMPS analysis failed, INFOG(1) = " + std::to_string(mumps_->infog[0]) +
          ", INFOG(2) = " + std::to_string(mumps_->infog[1]));
    fallback_.patternChanged();
  }
  bool factorize(const SparseMatrix& matrix) override {
    const double* from = matrix.valuePtr();
    for (std::size_t k = 0; k < upperEntries_.size(); ++k) values_[k] = from[upperEntries_[k]];
    // The inertia a quasi-definite matrix must have; a zero or missing diagonal entry means
    // it is not one.
    long negativeDiagonal = 0;
    bool quasiDefiniteDiagonal = true;
    for (const int q : diagonalEntries_) {
      const double d = q >= 0 ? from[q] : 0.0;
      negativeDiagonal += d < 0;
      quasiDefiniteDiagonal = quasiDefiniteDiagonal && d != 0;
    }
    if (quasiDefiniteDiagonal && factorizeWithMumps() &&
        (options_.pivotThreshold > 0 || mumps_->infog[11] == negativeDiagonal)) {
      fallback_.reset();
      return true;
    }
    return fallback_.factorize(matrix, failure_);
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override {
    if (fallback_.inUse()) {
      fallback_.solve(b, x);
      return;
    }
    if (x.data() != b.data()) x = b;  // MUMPS overwrites the right-hand side with x
    mumps_->nrhs = 1;
    mumps_->lrhs = mumps_->n;
    mumps_->rhs = x.data();
    run(3);
    if (mumps_->infog[0] < 0)
      throw std::runtime_error("MUMPS solve failed, INFOG(1) = " +
                               std::to_string(mumps_->infog[0]));
  }
  LinearSolverType type() const override { return LinearSolverType::mumps; }
  long fallbacks() const override { return fallback_.count(); }

 private:
  // JOB = 2; a workspace that the analysis estimated too small (delayed pivots, with
  // threshold pivoting) is enlarged and the factorization repeated.
  bool factorizeWithMumps() {
    for (int attempt = 0; attempt < 4; ++attempt) {
      run(2);
      const int status = mumps_->infog[0];
      if (status >= 0) return true;
      if (status == -8 || status == -9 || status == -14 || status == -15 || status == -17 ||
          status == -20) {
        icntl(14) = 2 * icntl(14) + 20;  // percent of the estimated workspace
        continue;
      }
      break;
    }
    failure_ = mumps_->infog[0] == -10
                   ? "MUMPS: singular matrix"
                   : "MUMPS factorization failed, INFOG(1) = " + std::to_string(mumps_->infog[0]);
    return false;
  }
  void run(int job) {
    mumps_->job = job;
    dmumps_c(mumps_.get());
  }
  // MUMPS's ICNTL(k) and CNTL(k) are numbered from 1.
  MUMPS_INT& icntl(int k) { return mumps_->icntl[k - 1]; }
  double& cntl(int k) { return mumps_->cntl[k - 1]; }

  MumpsOptions options_;
  std::unique_ptr<DMUMPS_STRUC_C> mumps_;  // MUMPS keeps pointers to its own fields
  bool initialized_ = false;
  std::vector<MUMPS_INT> rows_, columns_, pivotPositions_;
  std::vector<int> upperEntries_, diagonalEntries_;
  std::vector<double> values_;
  KluFallback fallback_;
};

std::unique_ptr<LinearSolver> makeUntimedLinearSolver(LinearSolverType type);

// `small` below `mumpsFrom` unknowns, mumps from there on, chosen at each analysis (each made
// on first use, so that a scene that stays small never starts MUMPS).
class SizeSwitchedSolver final : public LinearSolver {
 public:
  SizeSwitchedSolver(LinearSolverType small, int mumpsFrom)
      : smallType_(small), mumpsFrom_(mumpsFrom) {}
  void analyzePattern(const SparseMatrix& matrix) override {
    const bool large = matrix.rows() >= mumpsFrom_;
    auto& solver = large ? large_ : small_;
    if (!solver)
      solver = large ? std::make_unique<MumpsSolver>(MumpsOptions{})
                     : makeUntimedLinearSolver(smallType_);
    active_ = solver.get();
    active_->analyzePattern(matrix);
  }
  bool factorize(const SparseMatrix& matrix) override {
    const bool ok = active().factorize(matrix);
    failure_ = active().failure();
    return ok;
  }
  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::VectorXd& x) override {
    active().solve(b, x);
  }
  LinearSolverType type() const override { return active_ ? active_->type() : smallType_; }
  long fallbacks() const override {
    return (small_ ? small_->fallbacks() : 0) + (large_ ? large_->fallbacks() : 0);
  }

 private:
  LinearSolver& active() {
    if (!active_) throw std::logic_error("LinearSolver: factorize or solve before analyzePattern");
    return *active_;
  }
  LinearSolverType smallType_;
  int mumpsFrom_;
  std::unique_ptr<LinearSolver> small_, large_;
  LinearSolver* active_ = nullptr;
};

// The process's totals behind linearSolverTimes(). The step solver calls its linear solver
// from one thread; the sums are atomic only so that a solver used elsewhere (a second run in
// one process, a test) cannot make them torn.
struct TimeTotals {
  std::atomic<double> analysisSeconds{0}, factorizationSeconds{0}, solveSeconds{0};
  std::atomic<long> analyses{0}, factorizations{0}, solves{0};
  std::atomic<long> mumpsAnalyses{0}, largestSystem{0};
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
    if (inner_->type() == LinearSolverType::mumps) ++timeTotals().mumpsAnalyses;
    long largest = timeTotals().largestSystem.load();
    while (matrix.rows() > largest &&
           !timeTotals().largestSystem.compare_exchange_weak(largest, matrix.rows())) {
    }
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
    case LinearSolverType::mumps:
      return std::make_unique<MumpsSolver>(MumpsOptions{});
  }
  throw std::logic_error("makeLinearSolver: unknown type");
}

}  // namespace

LinearSolverTimes linearSolverTimes() {
  const TimeTotals& t = timeTotals();
  return {t.analysisSeconds.load(), t.factorizationSeconds.load(), t.solveSeconds.load(),
          t.analyses.load(),        t.factorizations.load(),       t.solves.load(),
          t.mumpsAnalyses.load(),   t.largestSystem.load()};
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

std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverChoice& choice) {
  if (choice.mumpsFromUnknowns <= 0) return makeLinearSolver(choice.type);
  keepFreedMemoryForReuse();
  return std::make_unique<TimedSolver>(
      std::make_unique<SizeSwitchedSolver>(choice.type, choice.mumpsFromUnknowns));
}

std::string linearSolverDescription(const LinearSolverChoice& choice) {
  const std::string name(linearSolverName(choice.type));
  if (choice.mumpsFromUnknowns <= 0) return name;
  return "mumps from " + std::to_string(choice.mumpsFromUnknowns) + " unknowns, " + name + " below";
}

bool openBlasLoaded() {
  // OpenBLAS's own entry point, in the global scope when libblas.so.3 is OpenBLAS's.
  return dlsym(RTLD_DEFAULT, "openblas_get_config") != nullptr;
}

std::unique_ptr<LinearSolver> makeMumpsSolver(const MumpsOptions& options) {
  keepFreedMemoryForReuse();
  return std::make_unique<TimedSolver>(std::make_unique<MumpsSolver>(options));
}

}  // namespace pfem
