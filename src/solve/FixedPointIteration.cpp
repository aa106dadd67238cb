#include "solve/FixedPointIteration.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <type_traits>

namespace pfem {

static_assert(std::is_same_v<realtype, double>, "KINSOL must be built in double precision");

namespace {

// KINSOL's Anderson acceleration spends its time in a few vector kernels on vectors of all
// the unknowns. SUNDIALS' serial kernels are plain loops, compiled without vectorization,
// and a dot product then waits on one chain of additions: perf showed them costing as much
// as the residual assembly. SUNDIALS lets a vector bring its own kernels;
// these are Eigen's (vectorized, several partial sums). Set on the vector KINSOL clones
// its work vectors from, so every vector it makes has them.
Eigen::Map<Eigen::VectorXd> view(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v))};
}
realtype dotProduct(N_Vector x, N_Vector y) { return view(x).dot(view(y)); }
void linearSum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  view(z) = a * view(x) + b * view(y);  // element by element: z may be x or y
}
void scale(realtype c, N_Vector x, N_Vector z) { view(z) = c * view(x); }
int dotProductMulti(int count, N_Vector x, N_Vector* ys, realtype* dots) {
  const auto xv = view(x);
  for (int i = 0; i < count; ++i) dots[i] = xv.dot(view(ys[i]));
  return 0;
}
int linearCombination(int count, realtype* c, N_Vector* xs, N_Vector z) {
  // z may be xs[0] (KINSOL does so): its own term first.
  auto zv = view(z);
  int first = 0;
  if (count > 0 && xs[0] == z) {
    zv *= c[0];
    first = 1;
  } else {
    zv.setZero();
  }
  for (int i = first; i < count; ++i) zv += c[i] * view(xs[i]);
  return 0;
}

void useEigenKernels(N_Vector v) {
  v->ops->nvdotprod = dotProduct;
  v->ops->nvlinearsum = linearSum;
  v->ops->nvscale = scale;
  v->ops->nvdotprodmulti = dotProductMulti;
  v->ops->nvlinearcombination = linearCombination;
}

}  // namespace

struct FixedPointIteration::Kinsol {
  SUNContext context = nullptr;
  void* memory = nullptr;
  // KINSOL iterates on the scaled variables z = scale * y, all of order one: its
  // Anderson least-squares problem uses plain dot products, which would otherwise see only
  // the largest entries (pressures in Pa beside velocities in m/s).
  Eigen::VectorXd z;
  N_Vector iterate = nullptr;  // wraps z (no copy)
  N_Vector unit = nullptr;     // ones: the scaling is already in z
  long size = -1;
  int depth = -1;
  // Per solve:
  const Map* map = nullptr;
  const Eigen::VectorXd* scale = nullptr;
  Eigen::VectorXd y, g;  // unscaled argument and value of the caller's map
  std::exception_ptr exception;
  std::string kinsolMessage;

  Kinsol() {
    if (SUNContext_Create(nullptr, &context) != 0)
      throw std::runtime_error("SUNDIALS: cannot create a context");
  }
  ~Kinsol() {
    release();
    SUNContext_Free(&context);
  }
  void release() {
    if (memory) KINFree(&memory);
    if (iterate) N_VDestroy(iterate);
    if (unit) N_VDestroy(unit);
    iterate = unit = nullptr;
    size = -1;
  }

  static int evaluate(N_Vector y, N_Vector g, void* data) {
    auto* self = static_cast<Kinsol*>(data);
    try {
      const long n = N_VGetLength(y);
      Eigen::Map<const Eigen::VectorXd> zv(N_VGetArrayPointer(y), n);
      Eigen::Map<Eigen::VectorXd> gz(N_VGetArrayPointer(g), n);
      self->y = zv.cwiseQuotient(*self->scale);
      if (!(*self->map)(self->y, self->g)) return -1;
      gz = self->g.cwiseProduct(*self->scale);
      return 0;
    } catch (...) {
      self->exception = std::current_exception();
      return -1;
    }
  }
  static void onError(int, const char*, const char* function, char* message, void* data) {
    static_cast<Kinsol*>(data)->kinsolMessage = std::string(function) + ": " + message;
  }

  void prepare(long n, int andersonDepth) {
    if (n != size || andersonDepth != depth) {
      release();
      z.resize(n);
      y.resize(n);
      g.resize(n);
      iterate = N_VMake_Serial(n, z.data(), context);
      unit = N_VNew_Serial(n, context);
      memory = KINCreate(context);
      if (!iterate || !unit || !memory) throw std::runtime_error("KINSOL: out of memory");
      N_VConst(1.0, unit);
      useEigenKernels(iterate);
      // The Anderson depth must be set before KINInit: set after it, KINSol crashes
      // (SUNDIALS 6.4 allocates the acceleration's memory in KINInit).
      check(KINSetMAA(memory, andersonDepth), "KINSetMAA");
      check(KINInit(memory, evaluate, iterate), "KINInit");
      check(KINSetUserData(memory, this), "KINSetUserData");
      check(KINSetErrHandlerFn(memory, onError, this), "KINSetErrHandlerFn");
      // Hand back the last accelerated iterate (the newest solve), not its predecessor.
      check(KINSetReturnNewest(memory, SUNTRUE), "KINSetReturnNewest");
      size = n;
      depth = andersonDepth;
    }
  }
  static void check(int flag, const char* what) {
    if (flag != KIN_SUCCESS)
      throw std::runtime_error(std::string("KINSOL: ") + what + " failed with flag " +
                               std::to_string(flag));
  }
};

FixedPointIteration::FixedPointIteration() : kinsol_(std::make_unique<Kinsol>()) {}
FixedPointIteration::~FixedPointIteration() = default;

FixedPointIteration::Result FixedPointIteration::solve(Eigen::VectorXd& y,
                                                       const Eigen::VectorXd& scale, const Map& map,
                                                       int andersonDepth, double tolerance,
                                                       int maxIterations,
                                                       const std::string* mapFailure) {
  if (scale.size() != y.size()) throw std::logic_error("FixedPointIteration: scale size");
  Result result;
  if (y.size() == 0) {  // nothing to iterate on
    result.converged = true;
    return result;
  }
  if (!(scale.array() > 0).all()) throw std::logic_error("FixedPointIteration: scale <= 0");
  Kinsol& k = *kinsol_;
  // More history than unknowns makes the Anderson least-squares problem rank-deficient.
  andersonDepth = std::min<long>(andersonDepth, y.size() - 1);
  k.prepare(static_cast<long>(y.size()), andersonDepth);
  k.z = y.cwiseProduct(scale);
  k.scale = &scale;
  Kinsol::check(KINSetFuncNormTol(k.memory, tolerance), "KINSetFuncNormTol");
  Kinsol::check(KINSetNumMaxIters(k.memory, maxIterations), "KINSetNumMaxIters");
  k.map = &map;
  k.exception = nullptr;
  k.kinsolMessage.clear();

  const int flag = KINSol(k.memory, k.iterate, KIN_FP, k.unit, k.unit);
  y = k.z.cwiseQuotient(scale);
  long iterations = 0;
  double norm = 0.0;
  KINGetNumNonlinSolvIters(k.memory, &iterations);
  KINGetFuncNorm(k.memory, &norm);
  if (k.exception) std::rethrow_exception(k.exception);

  result.iterations = static_cast<int>(iterations);
  result.updateNorm = norm;
  result.converged = flag == KIN_SUCCESS;
  if (!result.converged) {
    if (flag == KIN_MAXITER_REACHED)
      result.failure = "no convergence in " + std::to_string(maxIterations) +
                       " iterations (scaled update " + std::to_string(norm) + " > " +
                       std::to_string(tolerance) + ")";
    else if (flag == KIN_SYSFUNC_FAIL && mapFailure && !mapFailure->empty())
      result.failure = *mapFailure;
    else
      result.failure = "KINSOL failed with flag " + std::to_string(flag) +
                       (k.kinsolMessage.empty() ? "" : " (" + k.kinsolMessage + ")");
  }
  return result;
}

}  // namespace pfem
