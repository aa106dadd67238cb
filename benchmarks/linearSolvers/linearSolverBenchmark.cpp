// Sparse direct solvers on the monolithic PFEM step system of a damBreak water column
// (Martin & Moyce: a = 0.05715 m, height 2a, tank 5a), at a/8 ... a/64, and the cost of a
// whole step of PfemStepSolver with each solver. Prints markdown tables (README.md).
//
//   linearSolverBenchmark [--sizes 8,16,32,64] [--repeat 15] [--steps 40] [--onlySteps]
//                         [--defaultOnly]   (whole steps with the default StepSettings only:
//                                            for profiling)
//   linearSolverBenchmark --orderings [--sizes 64,128] [--repeat 3]
//                         (issue 13: the symmetric system only, the present ldlt against
//                          CHOLMOD's orderings (AMD, METIS, NESDIS) and its supernodal
//                          factorization, with the fill; benchmarks/scaling/README.md;
//                          --spdOnly: the rows on SPD values only, to compare BLAS libraries)
//   linearSolverBenchmark --mumps [--sizes 64,128] [--repeat 3] [--wall]
//                         (issue 13: the present ldlt against MUMPS with each ordering, with
//                          and without pivoting and scaling; --wall times by the wall clock,
//                          which a multithreaded BLAS needs: the thread's CPU time misses
//                          its other threads)
//
// Times are CPU time of this thread (the machine is shared), the median of `repeat` runs.
// "analyze" runs once per mesh (ordering and symbolic analysis), "factorize" once per
// nonlinear iteration at most, "solve" once per iteration.
#include <cholmod.h>

#include <Eigen/CholmodSupport>
#include <Eigen/KLUSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "fem/SystemAssembler.hpp"
#include "solve/LinearSolver.hpp"
#include "solve/PfemStepSolver.hpp"
#include "support/LatticeTank.hpp"

using namespace pfem;
using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

namespace {

constexpr double a = 0.05715, g = 9.81, rho = 1000.0, mu = 1e-3;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool wallClock = false;  // --wall

double cpuSeconds() {
  timespec t;
  clock_gettime(wallClock ? CLOCK_MONOTONIC : CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

template <class F>
double timeIt(F&& f, int repeat) {
  std::vector<double> t;
  for (int r = 0; r < repeat; ++r) {
    const double start = cpuSeconds();
    f();
    t.push_back(cpuSeconds() - start);
  }
  return median(t);
}

CaseState damBreakColumn(int perA) {
  LatticeTankOptions o;
  o.columns = perA;
  o.rows = 2 * perA;
  o.spacing = a / perA;
  o.tankColumns = 5 * perA;
  o.wallRows = 2 * perA + perA / 2;
  o.jitter = 0.1;  // PFEM meshes are irregular
  o.seed = 5;
  return makeLatticeTank(o);
}

TransportProperties water() { return TransportProperties::newtonian("water", rho, mu); }

// Courant 0.5 at the collapse velocity scale sqrt(2 g a).
double stepFor(int perA) { return 0.5 * (a / perA) / std::sqrt(2 * g * a); }

struct System {
  SpMat matrix;
  Eigen::VectorXd rhs;
  int particles = 0, activeNodes = 0;
};

System assembleSystem(int perA, bool inertia) {
  const CaseState state = damBreakColumn(perA);
  const fem::DofNumbering dofs(fem::WallConditions().constraints(state.nodes), state.triangles);
  fem::SystemAssembler assembler;
  assembler.buildPattern(dofs, state.triangles);
  const std::vector<double> density(state.triangles.size(), rho);
  const std::vector<double> viscosity(state.triangles.size(), mu);
  const fem::AssemblyParameters parameters{stepFor(perA), Vector(0, -g), 1.0, inertia};
  assembler.assemble(state.nodes.x, state.nodes.u, density, viscosity, parameters);
  System s{assembler.matrix(), assembler.rhs()};
  for (std::size_t n = 0; n < state.nodes.size(); ++n) {
    s.particles += !state.nodes.isWall(n);
    s.activeNodes += dofs.isActive(n);
  }
  return s;
}

// The heading of one system's table: its size, nonzeros and `what` (the assembly variant).
void printSystemHeading(int perA, const System& s, const std::string& what) {
  std::printf(
      "\n### a/%d: %d particles, %d nodes in the mesh, %ld unknowns, %ld non-zeros (%s)\n\n", perA,
      s.particles, s.activeNodes, static_cast<long>(s.matrix.rows()),
      static_cast<long>(s.matrix.nonZeros()), what.c_str());
}

struct Row {
  std::string name;
  double analyze = 0, factorize = 0, solve = 0, backwardError = 0;
};

// Normwise backward error ||Ax - b|| / (||A|| ||x|| + ||b||) in the max norm.
void accuracy(const SpMat& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x, Row& row) {
  const Eigen::VectorXd r = A * x - b;
  // The row sums in one pass over the columns: A.row(i) of a column-major matrix scans all
  // of A, which made this O(n nnz), minutes at 1e5 unknowns.
  Eigen::VectorXd rowSums = Eigen::VectorXd::Zero(A.rows());
  for (int c = 0; c < A.outerSize(); ++c)
    for (SpMat::InnerIterator it(A, c); it; ++it) rowSums[it.row()] += std::abs(it.value());
  const double normA = rowSums.size() ? rowSums.maxCoeff() : 0.0;
  row.backwardError = r.lpNorm<Eigen::Infinity>() /
                      (normA * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>());
}

template <class Solver>
Row eigenSolver(const std::string& name, const SpMat& A, const Eigen::VectorXd& b, int repeat,
                const std::function<void(Solver&)>& configure = {}) {
  Row row{name};
  Solver solver;
  if (configure) configure(solver);
  row.analyze = timeIt([&] { solver.analyzePattern(A); }, repeat);
  row.factorize = timeIt([&] { solver.factorize(A); }, repeat);
  if (solver.info() != Eigen::Success) {
    row.name += " (FAILED)";
    return row;
  }
  Eigen::VectorXd x;
  row.solve = timeIt([&] { x = solver.solve(b); }, repeat);
  accuracy(A, b, x, row);
  return row;
}

Row timeSolver(const std::string& name, LinearSolver& solver, const SpMat& A,
               const Eigen::VectorXd& b, int repeat) {
  Row row{name};
  // Every analysis is followed by one factorization with pivoting (what a remesh costs);
  // the repeated factorizations afterwards are what a nonlinear iteration costs.
  row.analyze = timeIt(
      [&] {
        solver.analyzePattern(A);
        solver.factorize(A);
      },
      repeat);
  row.factorize = timeIt([&] { solver.factorize(A); }, repeat);
  if (solver.fallbacks() > 0) row.name += " (KLU fallback)";
  Eigen::VectorXd x(b.size());
  row.solve = timeIt([&] { solver.solve(b, x); }, repeat);
  accuracy(A, b, x, row);
  return row;
}

Row pfemSolver(LinearSolverType type, const SpMat& A, const Eigen::VectorXd& b, int repeat) {
  return timeSolver("pfem " + std::string(linearSolverName(type)), *makeLinearSolver(type), A, b,
                    repeat);
}

void printRows(const std::vector<Row>& rows) {
  for (const Row& r : rows)
    std::printf("| %-32s | %9.3f | %9.3f | %7.3f | %8.1e |\n", r.name.c_str(), 1e3 * r.analyze,
                1e3 * r.factorize, 1e3 * r.solve, r.backwardError);
}

void solverTables(const std::vector<int>& sizes, int repeat) {
  for (int perA : sizes) {
    const System s = assembleSystem(perA, true);
    char step[32];
    std::snprintf(step, sizeof step, "dt = %.2e s", stepFor(perA));
    printSystemHeading(perA, s, step);
    std::printf(
        "| solver (unsymmetric, includeInertia yes) | analyze ms | factorize ms | solve ms | "
        "backward error |\n");
    std::printf("|---|---:|---:|---:|---:|\n");
    std::vector<Row> rows;
    rows.push_back(pfemSolver(LinearSolverType::klu, s.matrix, s.rhs, repeat));
    rows.push_back(pfemSolver(LinearSolverType::umfpack, s.matrix, s.rhs, repeat));
    rows.push_back(pfemSolver(LinearSolverType::sparseLU, s.matrix, s.rhs, repeat));
    rows.push_back(eigenSolver<Eigen::KLU<SpMat>>("Eigen KLU (klu_factor each time)", s.matrix,
                                                  s.rhs, repeat));
    rows.push_back(
        eigenSolver<Eigen::KLU<SpMat>>("Eigen KLU, no BTF", s.matrix, s.rhs, repeat,
                                       [](Eigen::KLU<SpMat>& k) { k.kluCommon().btf = 0; }));
    rows.push_back(eigenSolver<Eigen::UmfPackLU<SpMat>>("Eigen UmfPackLU (2 refinements)", s.matrix,
                                                        s.rhs, repeat));
    printRows(rows);

    const System sym = assembleSystem(perA, false);
    std::printf(
        "\n| solver (symmetric, includeInertia no) | analyze ms | factorize ms | solve ms | "
        "backward error |\n");
    std::printf("|---|---:|---:|---:|---:|\n");
    rows.clear();
    rows.push_back(pfemSolver(LinearSolverType::ldlt, sym.matrix, sym.rhs, repeat));
    rows.push_back(pfemSolver(LinearSolverType::klu, sym.matrix, sym.rhs, repeat));
    rows.push_back(eigenSolver<Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>>>(
        "Eigen SimplicialLDLT (AMD)", sym.matrix, sym.rhs, repeat));
    rows.push_back(eigenSolver<Eigen::CholmodDecomposition<SpMat, Eigen::Lower>>(
        "CHOLMOD simplicial LDLt", sym.matrix, sym.rhs, repeat,
        [](Eigen::CholmodDecomposition<SpMat, Eigen::Lower>& c) {
          c.setMode(Eigen::CholmodLDLt);
        }));
    printRows(rows);
  }
}

// One CHOLMOD factorization of the symmetric step matrix (its upper triangle), called
// through the C interface so that the ordering, simplicial LDL^T against supernodal LL^T
// and the fill can be chosen and read: Eigen's CholmodDecomposition hides the last two.
struct CholmodRow {
  Row row;
  double factorNonZeros = 0, flops = 0;
  std::string why;  // why it failed, or nothing
};

CholmodRow cholmodRow(const std::string& name, const SpMat& A, const Eigen::VectorXd& b, int repeat,
                      int ordering, bool supernodal) {
  CholmodRow out{{name}, 0, 0, {}};
  cholmod_common c;
  cholmod_start(&c);
  c.nmethods = 1;
  c.method[0].ordering = ordering;
  c.postorder = true;
  c.supernodal = supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  c.final_ll = supernodal;  // the supernodal factorization is LL^T only (CHOLMOD's user guide)
  c.quick_return_if_not_posdef = true;
  // A view of A: CHOLMOD reads the upper triangle (stype 1) of the full symmetric matrix.
  cholmod_sparse view{};
  view.nrow = view.ncol = static_cast<size_t>(A.rows());
  view.nzmax = static_cast<size_t>(A.nonZeros());
  view.p = const_cast<int*>(A.outerIndexPtr());
  view.i = const_cast<int*>(A.innerIndexPtr());
  view.x = const_cast<double*>(A.valuePtr());
  view.stype = 1;
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = true;
  view.packed = true;
  cholmod_factor* L = nullptr;
  out.row.analyze = timeIt(
      [&] {
        if (L) cholmod_free_factor(&L, &c);
        L = cholmod_analyze(&view, &c);
      },
      repeat);
  out.factorNonZeros = c.lnz;
  out.flops = c.fl;
  out.row.factorize = timeIt([&] { cholmod_factorize(&view, L, &c); }, repeat);
  if (c.status != CHOLMOD_OK || L->minor < L->n) {
    out.why = c.status == CHOLMOD_NOT_POSDEF
                  ? "not positive definite at column " + std::to_string(L->minor)
                  : "status " + std::to_string(c.status);
  } else {
    cholmod_dense bView{};
    bView.nrow = bView.d = bView.nzmax = static_cast<size_t>(b.size());
    bView.ncol = 1;
    bView.x = const_cast<double*>(b.data());
    bView.xtype = CHOLMOD_REAL;
    bView.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = nullptr;
    out.row.solve = timeIt(
        [&] {
          if (x) cholmod_free_dense(&x, &c);
          x = cholmod_solve(CHOLMOD_A, L, &bView, &c);
        },
        repeat);
    accuracy(A, b, Eigen::Map<const Eigen::VectorXd>(static_cast<double*>(x->x), b.size()),
             out.row);
    cholmod_free_dense(&x, &c);
  }
  cholmod_free_factor(&L, &c);
  cholmod_finish(&c);
  return out;
}

// Issue 13, item 2: MUMPS's multifrontal LDL^T against the present ldlt, per ordering, without
// pivoting (the default) and with MUMPS's threshold pivoting or scaling.
void mumpsTables(const std::vector<int>& sizes, int repeat) {
  using Ordering = MumpsOptions::Ordering;
  const struct {
    const char* name;
    MumpsOptions options;
  } variants[] = {
      {"MUMPS AMF (pfem mumps)", {Ordering::amf, 0.0, false}},
      {"MUMPS AMD", {Ordering::amd, 0.0, false}},
      {"MUMPS QAMD", {Ordering::qamd, 0.0, false}},
      {"MUMPS PORD", {Ordering::pord, 0.0, false}},
      {"MUMPS SCOTCH", {Ordering::scotch, 0.0, false}},
      {"MUMPS METIS (through CHOLMOD)", {Ordering::metis, 0.0, false}},
      {"MUMPS AMF, pivoting 0.01", {Ordering::amf, 0.01, false}},
      {"MUMPS AMF, scaling", {Ordering::amf, 0.0, true}},
  };
  for (int perA : sizes) {
    const System sym = assembleSystem(perA, false);
    printSystemHeading(perA, sym, "symmetric, includeInertia no");
    std::printf(
        "| solver | analyze ms | factorize ms | solve ms | backward error |\n"
        "|---|---:|---:|---:|---:|\n");
    std::vector<Row> rows{pfemSolver(LinearSolverType::ldlt, sym.matrix, sym.rhs, repeat)};
    auto print = [](const Row& r) {
      std::printf("| %-36s | %9.1f | %9.1f | %7.2f | %8.1e |\n", r.name.c_str(), 1e3 * r.analyze,
                  1e3 * r.factorize, 1e3 * r.solve, r.backwardError);
      std::fflush(stdout);
    };
    print(rows.back());
    for (const auto& v : variants)
      print(timeSolver(v.name, *makeMumpsSolver(v.options), sym.matrix, sym.rhs, repeat));
  }
}

// Issue 13, item 2: the orderings and the supernodal factorization at 1e4-1e5 unknowns.
// spdOnly: only the rows on SPD values (to compare BLAS libraries without the long rest).
void orderingTables(const std::vector<int>& sizes, int repeat, bool spdOnly) {
  for (int perA : sizes) {
    const System sym = assembleSystem(perA, false);
    printSystemHeading(perA, sym, "symmetric, includeInertia no");
    std::printf(
        "| solver | analyze ms | factorize ms | solve ms | backward error | nnz(L) | "
        "flops (1e6) |\n|---|---:|---:|---:|---:|---:|---:|\n");
    const Row present =
        spdOnly ? Row{} : pfemSolver(LinearSolverType::ldlt, sym.matrix, sym.rhs, repeat);
    if (!spdOnly)
      std::printf("| %-44s | %9.1f | %9.1f | %7.2f | %8.1e | (as AMD below) | |\n",
                  present.name.c_str(), 1e3 * present.analyze, 1e3 * present.factorize,
                  1e3 * present.solve, present.backwardError);
    const struct {
      const char* name;
      int ordering;
      bool supernodal;
    } variants[] = {
        {"CHOLMOD simplicial LDL^T, AMD", CHOLMOD_AMD, false},
        {"CHOLMOD simplicial LDL^T, METIS", CHOLMOD_METIS, false},
        {"CHOLMOD simplicial LDL^T, NESDIS", CHOLMOD_NESDIS, false},
        {"CHOLMOD supernodal LL^T, AMD", CHOLMOD_AMD, true},
        {"CHOLMOD supernodal LL^T, METIS", CHOLMOD_METIS, true},
    };
    // The supernodal factorization is LL^T, which the quasi-definite matrix has not. What it
    // would cost if it had (an upper bound of a supernodal LDL^T without pivoting, as MUMPS or
    // PARDISO do): the same pattern with SPD values, |K| made diagonally dominant.
    SpMat spd = sym.matrix;
    {
      Eigen::VectorXd rowSum = Eigen::VectorXd::Zero(spd.rows());
      for (int c = 0; c < spd.outerSize(); ++c)
        for (SpMat::InnerIterator it(spd, c); it; ++it) rowSum[it.row()] += std::abs(it.value());
      for (int c = 0; c < spd.outerSize(); ++c)
        for (SpMat::InnerIterator it(spd, c); it; ++it)
          it.valueRef() = it.row() == it.col() ? rowSum[c] + 1.0 : std::abs(it.value());
    }
    const Eigen::VectorXd spdRhs = spd * Eigen::VectorXd::Ones(spd.rows());
    for (const auto& v : variants) {
      if (spdOnly) break;
      const CholmodRow r =
          cholmodRow(v.name, sym.matrix, sym.rhs, repeat, v.ordering, v.supernodal);
      if (!r.why.empty())
        std::printf("| %-44s | %9.1f | %9.1f | - | FAILED: %s | %.3g | %.4g |\n",
                    r.row.name.c_str(), 1e3 * r.row.analyze, 1e3 * r.row.factorize, r.why.c_str(),
                    r.factorNonZeros, 1e-6 * r.flops);
      else
        std::printf("| %-44s | %9.1f | %9.1f | %7.2f | %8.1e | %.3g | %.4g |\n", r.row.name.c_str(),
                    1e3 * r.row.analyze, 1e3 * r.row.factorize, 1e3 * r.row.solve,
                    r.row.backwardError, r.factorNonZeros, 1e-6 * r.flops);
      std::fflush(stdout);
    }
    for (const int ordering : {CHOLMOD_AMD, CHOLMOD_METIS}) {
      for (const bool supernodal : {false, true}) {
        const std::string name = std::string(supernodal ? "supernodal LL^T" : "simplicial LDL^T") +
                                 (ordering == CHOLMOD_AMD ? ", AMD" : ", METIS") + ", SPD values";
        const CholmodRow r = cholmodRow(name, spd, spdRhs, repeat, ordering, supernodal);
        std::printf("| %-44s | %9.1f | %9.1f | %7.2f | %8.1e | %.3g | %.4g |\n", r.row.name.c_str(),
                    1e3 * r.row.analyze, 1e3 * r.row.factorize, 1e3 * r.row.solve,
                    r.row.backwardError, r.factorNonZeros, 1e-6 * r.flops);
        std::fflush(stdout);
      }
    }
  }
}

struct StepVariant {
  LinearSolverType linear;
  NonlinearSolverType nonlinear;
  Refactorization refactorize;
};

const char* refactorizeName(Refactorization r) {
  return r == Refactorization::everyIteration         ? "everyIteration"
         : r == Refactorization::untilNearlyConverged ? "untilNearlyConverged"
         : r == Refactorization::everyStep            ? "everyStep"
                                                      : "whenSlow";
}

void stepTables(const std::vector<int>& sizes, int steps, bool defaultOnly) {
  std::printf(
      "\n### Whole steps: damBreak column from rest, fixed mesh (no remeshing), dt at Courant "
      "0.5 of sqrt(2 g a), up to %d steps (until an element inverts); CPU ms per step, the "
      "first step's analysis included; solve() wall time split as StepReport reports it\n\n",
      steps);
  std::printf(
      "| size | linear | nonlinear | refactorize | unknowns | steps | iterations/step | "
      "factorizations/step | assembly | linear solve | other | step (CPU) |\n");
  std::printf("|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const std::vector<StepVariant> variants{
      {LinearSolverType::ldlt, NonlinearSolverType::anderson, Refactorization::whenSlow},
      {LinearSolverType::ldlt, NonlinearSolverType::anderson, Refactorization::everyStep},
      {LinearSolverType::ldlt, NonlinearSolverType::anderson, Refactorization::everyIteration},
      {LinearSolverType::klu, NonlinearSolverType::anderson, Refactorization::whenSlow},
      {LinearSolverType::klu, NonlinearSolverType::fixedPoint, Refactorization::whenSlow},
      {LinearSolverType::klu, NonlinearSolverType::anderson, Refactorization::everyStep},
      {LinearSolverType::klu, NonlinearSolverType::anderson, Refactorization::everyIteration},
      {LinearSolverType::klu, NonlinearSolverType::fixedPoint, Refactorization::everyIteration},
      {LinearSolverType::umfpack, NonlinearSolverType::anderson, Refactorization::whenSlow},
      {LinearSolverType::umfpack, NonlinearSolverType::anderson, Refactorization::everyIteration},
      {LinearSolverType::sparseLU, NonlinearSolverType::anderson, Refactorization::whenSlow},
      {LinearSolverType::sparseLU, NonlinearSolverType::anderson, Refactorization::everyIteration},
  };
  const StepSettings defaults;
  for (int perA : sizes)
    for (const StepVariant& v : variants) {
      if (defaultOnly &&
          (v.linear != defaults.linearSolver || v.nonlinear != defaults.nonlinearSolver ||
           v.refactorize != defaults.refactorize))
        continue;
      CaseState state = damBreakColumn(perA);
      StepSettings settings;
      settings.linearSolver = v.linear;
      settings.nonlinearSolver = v.nonlinear;
      settings.refactorize = v.refactorize;
      PfemStepSolver solver(settings, water());
      const double dt = stepFor(perA);
      double assembly = 0, linear = 0, other = 0, cpu = 0;
      long iterations = 0, factorizations = 0;
      int done = 0, unknowns = 0;
      for (int step = 0; step < steps; ++step) {
        const double start = cpuSeconds();
        const StepReport r =
            solver.solve(state.nodes, state.triangles, dt, Vector(0, -g), step == 0);
        cpu += cpuSeconds() - start;
        if (!r.converged) break;  // the fixed mesh has tangled: the end of this run
        assembly += r.assemblySeconds;
        linear += r.linearSolveSeconds;
        other += r.otherSeconds;
        iterations += r.iterations;
        factorizations += r.factorizations;
        unknowns = r.unknowns;
        ++done;
        for (std::size_t n = 0; n < state.nodes.size(); ++n)
          state.nodes.x[n] += dt * state.nodes.u[n];
      }
      if (done == 0) continue;
      const double per = 1e3 / done;
      std::printf("| a/%d | %s | %s | %s | %d | %d | %.2f | %.2f | %.3f | %.3f | %.3f | %.3f |\n",
                  perA, std::string(linearSolverName(v.linear)).c_str(),
                  v.nonlinear == NonlinearSolverType::anderson ? "anderson" : "fixedPoint",
                  refactorizeName(v.refactorize), unknowns, done, double(iterations) / done,
                  double(factorizations) / done, assembly * per, linear * per, other * per,
                  cpu * per);
    }
}

std::vector<int> parseSizes(const char* text) {
  std::vector<int> sizes;
  for (const char* p = text; *p;) {
    sizes.push_back(std::atoi(p));
    while (*p && *p != ',') ++p;
    if (*p == ',') ++p;
  }
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{8, 16, 32, 64};
  int repeat = 15, steps = 40;
  bool onlySteps = false, defaultOnly = false, orderings = false, spdOnly = false, mumps = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc)
      sizes = parseSizes(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
      steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--onlySteps"))
      onlySteps = true;
    else if (!std::strcmp(argv[i], "--orderings"))
      orderings = true;
    else if (!std::strcmp(argv[i], "--spdOnly"))
      orderings = spdOnly = true;
    else if (!std::strcmp(argv[i], "--mumps"))
      mumps = true;
    else if (!std::strcmp(argv[i], "--wall"))
      wallClock = true;
    else if (!std::strcmp(argv[i], "--defaultOnly"))
      defaultOnly = onlySteps = true;
    else {
      std::fprintf(stderr,
                   "usage: linearSolverBenchmark [--sizes 8,16,32,64] [--repeat 15] "
                   "[--steps 40] [--onlySteps] [--defaultOnly] [--orderings] [--spdOnly] "
                   "[--mumps] [--wall]\n");
      return 1;
    }
  }
  if (mumps) {
    mumpsTables(sizes, repeat);
    return 0;
  }
  if (orderings) {
    orderingTables(sizes, repeat, spdOnly);
    return 0;
  }
  if (!onlySteps) solverTables(sizes, repeat);
  stepTables(sizes, steps, defaultOnly);
  return 0;
}
