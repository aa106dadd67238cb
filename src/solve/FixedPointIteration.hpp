#pragma once
// y = G(y) by SUNDIALS KINSOL's fixed-point iteration (KIN_FP), optionally with Anderson
// acceleration. The only KINSOL user (doc/theory.md, "Cost of a step"); no SUNDIALS type
// appears here.
// KINSOL's memory is made once and kept while the size and depth stay the same (between
// remeshes), so a step allocates nothing.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

namespace pfem {

class FixedPointIteration {
 public:
  // Writes g = G(y). Returns false when G cannot be evaluated at y (the iteration then stops
  // and solve() reports `failure`, which the map should set).
  using Map = std::function<bool(const Eigen::VectorXd& y, Eigen::VectorXd& g)>;

  struct Result {
    bool converged = false;
    int iterations = 0;       // evaluations of G
    double updateNorm = 0.0;  // max_k |scale_k (y_new - y)_k| of the last iteration
    std::string failure;      // why it did not converge
  };

  FixedPointIteration();
  ~FixedPointIteration();
  FixedPointIteration(const FixedPointIteration&) = delete;
  FixedPointIteration& operator=(const FixedPointIteration&) = delete;

  // Iterates from the initial guess in `y` and leaves the newest iterate there. Converged
  // when the scaled update max_k |scale_k (y_{m+1} - y_m)_k| <= tolerance; scale > 0 is the
  // reciprocal of each unknown's reference magnitude. andersonDepth 0
  // is the plain fixed-point iteration y_{m+1} = G(y_m); the depth is capped at size - 1.
  // `failure` is what the map reported
  // when it returned false. Exceptions thrown by the map propagate (after KINSOL is left).
  Result solve(Eigen::VectorXd& y, const Eigen::VectorXd& scale, const Map& map, int andersonDepth,
               double tolerance, int maxIterations, const std::string* mapFailure = nullptr);

 private:
  struct Kinsol;
  std::unique_ptr<Kinsol> kinsol_;
};

}  // namespace pfem
