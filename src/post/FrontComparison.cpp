#include "post/FrontComparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pfem {

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double s) {
  if (t.empty()) throw std::invalid_argument("interpolate: empty curve");
  if (s <= t.front()) return y.front();
  if (s >= t.back()) return y.back();
  const auto upper = std::upper_bound(t.begin(), t.end(), s);
  const std::size_t k = std::size_t(upper - t.begin());
  const double w = (s - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - w) * y[k - 1] + w * y[k];
}

namespace {
double rmsError(const std::vector<double>& simulatedT, const std::vector<double>& simulatedZ,
                const std::vector<double>& referenceT, const std::vector<double>& referenceZ,
                double Tmin, double Tmax, double delay, int& points) {
  double sum = 0;
  points = 0;
  for (std::size_t k = 0; k < referenceT.size(); ++k) {
    const double T = referenceT[k];
    if (T < Tmin || T > Tmax) continue;
    const double shifted = T - delay;  // the delayed simulation at T is the original at T - dT
    if (shifted < simulatedT.front() || shifted > simulatedT.back()) continue;
    const double e = (interpolate(simulatedT, simulatedZ, shifted) - referenceZ[k]) / referenceZ[k];
    sum += e * e;
    ++points;
  }
  return points ? std::sqrt(sum / points) : std::numeric_limits<double>::infinity();
}
}  // namespace

FrontComparison compareFront(const std::vector<double>& simulatedT,
                             const std::vector<double>& simulatedZ,
                             const std::vector<double>& referenceT,
                             const std::vector<double>& referenceZ, double Tmin, double Tmax,
                             double maxDelay) {
  FrontComparison c;
  if (simulatedT.size() < 2) throw std::invalid_argument("compareFront: simulated curve too short");
  int points = 0;
  c.rawError = rmsError(simulatedT, simulatedZ, referenceT, referenceZ, Tmin, Tmax, 0.0, points);
  c.delayedError = c.rawError;
  c.points = points;
  // A scan at 1e-4 resolution: the error is piecewise smooth in dT and the range is short.
  const int steps = int(std::lround(maxDelay / 1e-4));
  for (int s = 1; s <= steps; ++s) {
    const double delay = maxDelay * s / steps;
    int n = 0;
    const double e = rmsError(simulatedT, simulatedZ, referenceT, referenceZ, Tmin, Tmax, delay, n);
    // Only delays that still compare every point count (a shift must not drop points).
    if (n == c.points && e < c.delayedError) c.delayedError = e, c.delay = delay;
  }
  return c;
}

}  // namespace pfem
