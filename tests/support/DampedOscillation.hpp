#pragma once
// Test support: the least-squares fit of a damped oscillation
//   x(t) = mean + exp(-decay t) (a cos(omega t) + b sin(omega t))
// to samples (t_k, x_k). For given (omega, decay) the fit is linear in (mean, a, b); the
// pair is found by a grid search refined three times. It uses the whole record, so the
// small jumps that remeshing gives a signal do not count the way they do at a zero crossing
// (where one jump can make two crossings of one).
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace pfem::test {

struct DampedOscillation {
  double omega = 0, decay = 0, mean = 0, amplitude = 0;
  double rmsResidual = 0;  // of the samples about the fitted curve
};

inline DampedOscillation fitDampedOscillation(const std::vector<double>& t,
                                              const std::vector<double>& x, double omegaGuess) {
  if (t.size() != x.size() || t.size() < 4 || !(omegaGuess > 0))
    throw std::invalid_argument("fitDampedOscillation: need >= 4 samples and omegaGuess > 0");
  const Eigen::Index m = static_cast<Eigen::Index>(t.size());
  const Eigen::Map<const Eigen::VectorXd> tv(t.data(), m), xv(x.data(), m);
  Eigen::MatrixXd basis(m, 3);
  auto fit = [&](double omega, double decay, Eigen::Vector3d& coefficients) {
    const Eigen::ArrayXd envelope = (-decay * tv.array()).exp();
    basis.col(0).setOnes();
    basis.col(1) = (envelope * (omega * tv.array()).cos()).matrix();
    basis.col(2) = (envelope * (omega * tv.array()).sin()).matrix();
    coefficients = basis.colPivHouseholderQr().solve(xv);
    return (xv - basis * coefficients).squaredNorm();
  };
  // omega within +-50% of the guess, decay from 0 to omega / 2 (a quality factor above 1).
  double bestOmega = omegaGuess, bestDecay = 0, best = INFINITY;
  double omegaStep = omegaGuess / 400, decayStep = omegaGuess / 80;
  Eigen::Vector3d coefficients;
  for (int k = 0; k <= 400; ++k)
    for (int j = 0; j <= 40; ++j) {
      const double omega = 0.5 * omegaGuess + k * omegaStep, decay = j * decayStep;
      if (const double r = fit(omega, decay, coefficients); r < best) {
        best = r;
        bestOmega = omega;
        bestDecay = decay;
      }
    }
  for (int level = 0; level < 3; ++level) {
    const double omega0 = bestOmega, decay0 = bestDecay;
    omegaStep /= 10;
    decayStep /= 10;
    for (int k = -10; k <= 10; ++k)
      for (int j = -10; j <= 10; ++j) {
        const double omega = omega0 + k * omegaStep, decay = std::max(0.0, decay0 + j * decayStep);
        if (const double r = fit(omega, decay, coefficients); r < best) {
          best = r;
          bestOmega = omega;
          bestDecay = decay;
        }
      }
  }
  DampedOscillation result;
  result.omega = bestOmega;
  result.decay = bestDecay;
  result.rmsResidual = std::sqrt(fit(bestOmega, bestDecay, coefficients) / m);
  result.mean = coefficients[0];
  result.amplitude = std::hypot(coefficients[1], coefficients[2]);
  return result;
}

}  // namespace pfem::test
