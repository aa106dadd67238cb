// The sparse direct solvers on the PFEM saddle-point system of a jittered water column
// (tests/support/LatticeTank.hpp): they agree with each other and with a manufactured solution,
// stay accurate when the values change on a kept pattern (refactorization), report
// singular matrices, and the LDL^T solver hands matrices that are not quasi-definite to KLU.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <random>

#include "fem/SystemAssembler.hpp"
#include "solve/LinearSolver.hpp"
#include "support/LatticeTank.hpp"

namespace pfem {
namespace {

using SparseMatrix = LinearSolver::SparseMatrix;

const std::vector<LinearSolverType> allTypes{LinearSolverType::sparseLU, LinearSolverType::umfpack,
                                             LinearSolverType::klu, LinearSolverType::ldlt,
                                             LinearSolverType::mumps};

// ldlt and mumps read the upper triangle only: the symmetric system.
bool symmetricOnly(LinearSolverType type) {
  return type == LinearSolverType::ldlt || type == LinearSolverType::mumps;
}

struct SaddleSystem {
  CaseState state;
  fem::DofNumbering dofs;
  fem::SystemAssembler assembler;
  std::vector<bool> isPressure;  // per unknown

  explicit SaddleSystem(double jitter) {
    LatticeTankOptions o;
    o.columns = 10;
    o.rows = 14;
    o.spacing = 0.01;
    o.tankColumns = 20;  // a dam-break column: free surface on top and on the right
    o.wallRows = 16;
    o.jitter = jitter;
    state = makeLatticeTank(o);
    dofs = fem::DofNumbering(fem::WallConditions().constraints(state.nodes), state.triangles);
    assembler.buildPattern(dofs, state.triangles);
    isPressure.assign(dofs.size(), false);
    for (std::size_t n = 0; n < state.nodes.size(); ++n)
      if (const int d = dofs.dof(n, fem::pressureComponent); d >= 0) isPressure[d] = true;
  }
  // Assembles with particles moved by dt u (a moving configuration) for a given dt.
  void assemble(double dt, bool inertia) {
    std::vector<Vector> x = state.nodes.x, u(state.nodes.size(), Vector::Zero());
    for (std::size_t n = 0; n < x.size(); ++n)
      if (!state.nodes.isWall(n)) {
        u[n] = Vector(0.3 * x[n].y(), -0.2 * x[n].x());
        x[n] += dt * u[n];
      }
    const std::vector<double> density(state.triangles.size(), 1000.0);
    const std::vector<double> viscosity(state.triangles.size(), 1e-3);
    ASSERT_EQ(assembler.assemble(x, u, density, viscosity, {dt, Vector(0, -9.81), 1.0, inertia}),
              -1);
  }
  // max |a - b| / max |b| over the velocities and over the pressures (they differ by ~1e5).
  double blockError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    double error[2] = {0, 0}, scale[2] = {0, 0};
    for (Eigen::Index k = 0; k < a.size(); ++k) {
      const int block = isPressure[k];
      error[block] = std::max(error[block], std::abs(a[k] - b[k]));
      scale[block] = std::max(scale[block], std::abs(b[k]));
    }
    return std::max(error[0] / scale[0], error[1] / scale[1]);
  }
};

Eigen::VectorXd manufactured(const SaddleSystem& s) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::VectorXd x(s.dofs.size());
  for (Eigen::Index k = 0; k < x.size(); ++k)  // velocities ~0.1 m/s, pressures ~1e3 Pa
    x[k] = s.isPressure[k] ? 1e3 * (1.5 + value(random)) : 0.1 * value(random);
  return x;
}

TEST(LinearSolver, AllSolversAgreeOnTheSaddleSystem) {
  for (bool inertia : {true, false}) {
    SCOPED_TRACE(inertia ? "unsymmetric (PSPG inertia)" : "symmetric");
    SaddleSystem s(0.2);
    s.assemble(1e-3, inertia);
    const SparseMatrix& A = s.assembler.matrix();
    const Eigen::VectorXd exact = manufactured(s);
    const Eigen::VectorXd b = A * exact;
    std::vector<Eigen::VectorXd> solutions;
    for (LinearSolverType type : allTypes) {
      if (symmetricOnly(type) && inertia) continue;
      SCOPED_TRACE(std::string(linearSolverName(type)));
      auto solver = makeLinearSolver(type);
      EXPECT_EQ(solver->type(), type);
      solver->analyzePattern(A);
      ASSERT_TRUE(solver->factorize(A)) << solver->failure();
      Eigen::VectorXd x;
      solver->solve(b, x);
      // Errors seen: ~1e-15 (KLU, UMFPACK, LDL^T) to ~1e-12 (Eigen SparseLU);
      // 1e-10 leaves room for other meshes without hiding a wrong factorization (~1).
      EXPECT_LT(s.blockError(x, exact), 1e-10);
      solutions.push_back(x);
    }
    for (std::size_t k = 1; k < solutions.size(); ++k)
      EXPECT_LT(s.blockError(solutions[k], solutions[0]), 1e-10);
  }
}

TEST(LinearSolver, RefactorizationOnTheSamePatternStaysAccurate) {
  SaddleSystem s(0.15);
  for (LinearSolverType type : allTypes) {
    SCOPED_TRACE(std::string(linearSolverName(type)));
    auto solver = makeLinearSolver(type);
    bool analysed = false;
    // Values change by a factor 3 in dt (mass and tau) and by the motion: the pivots kept by
    // KLU's refactorization must still be good, the others refactorize from scratch.
    for (double dt : {1e-3, 1.5e-3, 3e-3, 1e-3}) {
      s.assemble(dt, !symmetricOnly(type));  // LDL^T: the symmetric system
      const SparseMatrix& A = s.assembler.matrix();
      if (!analysed) solver->analyzePattern(A);
      analysed = true;
      ASSERT_TRUE(solver->factorize(A)) << solver->failure();
      const Eigen::VectorXd exact = manufactured(s);
      Eigen::VectorXd x = A * exact;
      solver->solve(x, x);  // in place
      EXPECT_LT(s.blockError(x, exact), 1e-10) << "dt " << dt;
    }
  }
}

SparseMatrix fromDense(const Eigen::MatrixXd& dense) {
  // Keeps explicit zeros on the diagonal and where the transpose is non-zero, so that the
  // pattern is symmetric and the same for matrices that differ only in values.
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < dense.cols(); ++j)
    for (int i = 0; i < dense.rows(); ++i)
      if (i == j || dense(i, j) != 0.0 || dense(j, i) != 0.0)
        entries.emplace_back(i, j, dense(i, j));
  SparseMatrix A(dense.rows(), dense.cols());
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

TEST(LinearSolver, ReportsSingularMatrices) {
  Eigen::MatrixXd dense(3, 3);
  dense << 1, 1, 0, 1, 1, 0, 0, 0, 1;  // rank 2
  const SparseMatrix A = fromDense(dense);
  for (LinearSolverType type : allTypes) {
    SCOPED_TRACE(std::string(linearSolverName(type)));
    auto solver = makeLinearSolver(type);
    solver->analyzePattern(A);
    EXPECT_FALSE(solver->factorize(A));
    EXPECT_FALSE(solver->failure().empty());
  }
}

TEST(LinearSolver, LdltHandsMatricesThatAreNotQuasiDefiniteToKLU) {
  const Eigen::Vector3d exact(1.0, -2.0, 0.5);
  Eigen::VectorXd x;
  Eigen::MatrixXd dense(3, 3);
  dense << 0, 2, 0, 2, 0, 3, 0, 3, 4;  // symmetric, zero first pivot: needs pivoting
  const SparseMatrix A = fromDense(dense);
  auto solver = makeLinearSolver(LinearSolverType::ldlt);
  solver->analyzePattern(A);
  ASSERT_TRUE(solver->factorize(A)) << solver->failure();
  EXPECT_EQ(solver->fallbacks(), 1);
  solver->solve(A * exact, x);
  EXPECT_LT((x - exact).norm(), 1e-14);
  // Same pattern, quasi-definite values (here positive definite): back to LDL^T.
  dense(0, 0) = 5.0;
  dense(1, 1) = 6.0;
  const SparseMatrix B = fromDense(dense);
  ASSERT_TRUE(solver->factorize(B));
  EXPECT_EQ(solver->fallbacks(), 1);
  solver->solve(B * exact, x);
  EXPECT_LT((x - exact).norm(), 1e-14);
  // Indefinite with a positive diagonal: LDL^T exists but some pivot is negative under a
  // positive diagonal entry, whatever the ordering (else the matrix would be positive
  // definite). Not quasi-definite: to KLU.
  dense << 1, 2, 0, 2, 1, 3, 0, 3, 4;
  const SparseMatrix C = fromDense(dense);
  ASSERT_TRUE(solver->factorize(C));
  EXPECT_EQ(solver->fallbacks(), 2);
  solver->solve(C * exact, x);
  EXPECT_LT((x - exact).norm(), 1e-14);
}

// Normwise backward error ||Ax - b|| / (||A|| ||x|| + ||b||), max norms.
double backwardError(const SparseMatrix& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  Eigen::VectorXd rowSums = Eigen::VectorXd::Zero(A.rows());
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) rowSums[it.row()] += std::abs(it.value());
  return (A * x - b).lpNorm<Eigen::Infinity>() /
         (rowSums.maxCoeff() * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>());
}

// MUMPS's LDL^T without pivoting on the quasi-definite saddle system, under each of the
// orderings the benchmark compares and with its threshold pivoting: backward stable, and no
// KLU fallback (its negative pivots are the pressure unknowns).
TEST(LinearSolver, MumpsSolvesTheQuasiDefiniteSystemToRoundoff) {
  SaddleSystem s(0.2);
  s.assemble(1e-3, false);
  const SparseMatrix& A = s.assembler.matrix();
  const Eigen::VectorXd b = A * manufactured(s);
  using Ordering = MumpsOptions::Ordering;
  for (const Ordering ordering : {Ordering::scotch, Ordering::metis, Ordering::pord, Ordering::amd,
                                  Ordering::amf, Ordering::qamd})
    for (const double threshold : {0.0, 0.01}) {
      SCOPED_TRACE("ordering " + std::to_string(static_cast<int>(ordering)) + ", threshold " +
                   std::to_string(threshold));
      auto solver = makeMumpsSolver({ordering, threshold, threshold > 0});
      EXPECT_EQ(solver->type(), LinearSolverType::mumps);
      solver->analyzePattern(A);
      ASSERT_TRUE(solver->factorize(A)) << solver->failure();
      EXPECT_EQ(solver->fallbacks(), 0);
      Eigen::VectorXd x;
      solver->solve(b, x);
      EXPECT_LT(backwardError(A, x, b), 1e-12);
      EXPECT_LT(s.blockError(x, manufactured(s)), 1e-10);
    }
}

// The inertia check: a symmetric matrix whose negative pivots are not as many as its negative
// diagonal entries is not quasi-definite, and goes to KLU; a quasi-definite one with the
// same pattern comes back to MUMPS.
TEST(LinearSolver, MumpsHandsMatricesOfTheWrongInertiaToKLU) {
  const Eigen::Vector3d exact(1.0, -2.0, 0.5);
  Eigen::VectorXd x;
  Eigen::MatrixXd dense(3, 3);
  // Quasi-definite: [2 1; 1 3] positive definite, then a negative pressure-like pivot.
  dense << 2, 1, 1, 1, 3, 0, 1, 0, -4;
  const SparseMatrix quasiDefinite = fromDense(dense);
  auto solver = makeLinearSolver(LinearSolverType::mumps);
  solver->analyzePattern(quasiDefinite);
  ASSERT_TRUE(solver->factorize(quasiDefinite)) << solver->failure();
  EXPECT_EQ(solver->fallbacks(), 0);
  solver->solve(quasiDefinite * exact, x);
  EXPECT_LT((x - exact).norm(), 1e-14);
  // Positive diagonal, one negative eigenvalue (det < 0): one negative pivot where none was
  // expected, in any ordering.
  dense << 1, 2, 0, 2, 1, 3, 0, 3, 4;
  const SparseMatrix indefinite = fromDense(dense);
  ASSERT_TRUE(solver->factorize(indefinite)) << solver->failure();
  EXPECT_EQ(solver->fallbacks(), 1);
  solver->solve(indefinite * exact, x);
  EXPECT_LT((x - exact).norm(), 1e-13);
  // A zero diagonal entry: not quasi-definite, to KLU without asking MUMPS.
  dense << 0, 2, 0, 2, 0, 3, 0, 3, 4;
  const SparseMatrix zeroDiagonal = fromDense(dense);
  ASSERT_TRUE(solver->factorize(zeroDiagonal)) << solver->failure();
  EXPECT_EQ(solver->fallbacks(), 2);
  solver->solve(zeroDiagonal * exact, x);
  EXPECT_LT((x - exact).norm(), 1e-13);
  // Back to MUMPS.
  ASSERT_TRUE(solver->factorize(quasiDefinite));
  EXPECT_EQ(solver->fallbacks(), 2);
  solver->solve(quasiDefinite * exact, x);
  EXPECT_LT((x - exact).norm(), 1e-14);
}

// The run's summary splits the linear solve by these totals (post/RunStatistics): each call
// counts once and no total goes down (ReportsSingularMatrices: a failure's reason still
// comes through the timing wrapper).
TEST(LinearSolver, TimesEachCallForTheSummary) {
  SaddleSystem s(0.2);
  s.assemble(1e-3, false);
  const SparseMatrix& A = s.assembler.matrix();
  for (const LinearSolverType type : {LinearSolverType::ldlt, LinearSolverType::mumps}) {
    SCOPED_TRACE(std::string(linearSolverName(type)));
    const LinearSolverTimes before = linearSolverTimes();
    auto solver = makeLinearSolver(type);
    solver->analyzePattern(A);
    ASSERT_TRUE(solver->factorize(A)) << solver->failure();
    ASSERT_TRUE(solver->factorize(A)) << solver->failure();
    Eigen::VectorXd x;
    solver->solve(A * manufactured(s), x);
    EXPECT_LT(s.blockError(x, manufactured(s)), 1e-10);
    const LinearSolverTimes after = linearSolverTimes();
    EXPECT_EQ(after.analyses - before.analyses, 1);
    EXPECT_EQ(after.factorizations - before.factorizations, 2);
    EXPECT_EQ(after.solves - before.solves, 1);
    EXPECT_GE(after.analysisSeconds, before.analysisSeconds);
    EXPECT_GE(after.factorizationSeconds, before.factorizationSeconds);
    EXPECT_GE(after.solveSeconds, before.solveSeconds);
  }
}

// The default with OpenBLAS (chooseLinearSolver): ldlt below the switch, mumps from
// it, chosen per analysed pattern; both solve the system.
TEST(LinearSolver, ASizeSwitchedChoiceTakesMumpsFromItsSize) {
  SaddleSystem s(0.2);
  s.assemble(1e-3, false);
  const SparseMatrix& A = s.assembler.matrix();
  const int n = static_cast<int>(A.rows());
  for (const auto& [switchAt, expected] :
       {std::pair{n, LinearSolverType::mumps}, std::pair{n + 1, LinearSolverType::ldlt}}) {
    const LinearSolverChoice choice{LinearSolverType::ldlt, switchAt, ""};
    auto solver = makeLinearSolver(choice);
    solver->analyzePattern(A);
    EXPECT_EQ(solver->type(), expected);
    ASSERT_TRUE(solver->factorize(A)) << solver->failure();
    Eigen::VectorXd x;
    solver->solve(A * manufactured(s), x);
    EXPECT_LT(s.blockError(x, manufactured(s)), 1e-10);
  }
  EXPECT_EQ(linearSolverDescription({LinearSolverType::ldlt, 10000, ""}),
            "mumps from 10000 unknowns, ldlt below");
  EXPECT_EQ(linearSolverDescription({LinearSolverType::klu, 0, ""}), "klu");
}

// Resident memory of this process [bytes], from /proc/self/statm (its second field, pages).
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0, resident = 0;
  statm >> size >> resident;
  return resident * 4096.0;
}

// With the solvers' policy on (freed blocks kept for reuse, set by makeLinearSolver), a
// freed 64 MiB block stays resident; returnFreedMemory hands its pages back. (glibc: the
// block comes from the heap, below the raised mmap threshold, and no trim follows its free.)
TEST(LinearSolver, ReturnFreedMemoryHandsFreedPagesBack) {
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "glibc's own allocator only";
#else
  (void)makeLinearSolver(LinearSolverType::ldlt);
  constexpr std::size_t bytes = 64u << 20;
  const double before = residentBytes();
  {
    const auto block = std::make_unique<char[]>(bytes);
    std::memset(block.get(), 1, bytes);  // touch every page
    ASSERT_GT(residentBytes() - before, 0.9 * bytes);
  }
  const double afterFree = residentBytes();
  EXPECT_GT(afterFree - before, 0.9 * bytes) << "the policy kept nothing";
  returnFreedMemory();
  EXPECT_LT(residentBytes() - before, 0.1 * bytes);
#endif
}

TEST(LinearSolver, NamesRoundTrip) {
  for (LinearSolverType type : allTypes)
    EXPECT_EQ(linearSolverFromName(linearSolverName(type)), type);
  EXPECT_FALSE(linearSolverFromName("cholesky").has_value());
  EXPECT_EQ(linearSolverNames().size(), allTypes.size());
}

}  // namespace
}  // namespace pfem
