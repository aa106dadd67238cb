#include "materials/BinghamMohrCoulomb.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace pfem {

namespace {
std::string number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}
}  // namespace

BinghamMohrCoulomb::BinghamMohrCoulomb(std::string phase, const Parameters& parameters)
    : ConstitutiveLaw(std::move(phase), parameters.density),
      parameters_(parameters),
      tanPhi_(std::tan(parameters.frictionAngleDegrees * std::numbers::pi / 180.0)) {}

BinghamMohrCoulomb BinghamMohrCoulomb::read(const std::string& phase, const Dictionary& dict) {
  dict.checkKeys({"transportModel", "rho", "mu", "phi", "c", "n", "G"});
  Parameters m;
  m.density = readDensity(dict);
  m.viscosity = readViscosity(dict);
  m.frictionAngleDegrees = dict.getDimensioned("phi", dimensions::dimless);
  if (!(m.frictionAngleDegrees >= 0.0 && m.frictionAngleDegrees < 90.0))
    dict.error("phi", "the friction angle must be in [0, 90) degrees, found " +
                          number(m.frictionAngleDegrees));
  m.cohesion = dict.getDimensioned("c", dimensions::pressure);
  if (!(m.cohesion >= 0.0))
    dict.error("c", "the cohesion must be >= 0 [Pa], found " + number(m.cohesion));
  m.regularization = dict.getDimensioned("n", dimensions::time);
  if (!(m.regularization > 0.0))
    dict.error("n",
               "the regularization exponent must be > 0 [s], found " + number(m.regularization));
  if (dict.found("G")) {
    const double G = dict.getDimensioned("G", dimensions::pressure);
    if (!(G > 0.0)) dict.error("G", "the shear modulus must be > 0 [Pa], found " + number(G));
    m.shearModulus = G;
  }
  return BinghamMohrCoulomb(phase, m);
}

double BinghamMohrCoulomb::yieldStress(double pressure) const {
  return parameters_.cohesion + std::max(pressure, 0.0) * tanPhi_;
}

StressResponse BinghamMohrCoulomb::viscoplastic(const Tensor& strainRate, double pressure) const {
  const double n = parameters_.regularization;
  const double rate = shearRate(strainRate);
  const double x = n * rate;
  const double yield = yieldStress(pressure);
  // r(g) = (1 - exp(-n g)) / g and its slope r'(g) = (x exp(-x) - (1 - exp(-x))) / g^2 with
  // x = n g; near x = 0 both from their series, which the closed forms would lose to
  // cancellation (r -> n, r' -> -n^2 / 2).
  double regularized, slope;
  if (x < 1e-4) {
    regularized = n * (1.0 - x / 2.0 + x * x / 6.0 - x * x * x / 24.0);
    slope = n * n * (-0.5 + x / 3.0 - x * x / 8.0 + x * x * x / 30.0);
  } else {
    const double oneMinusExp = -std::expm1(-x);
    regularized = oneMinusExp / rate;
    slope = (x * std::exp(-x) - oneMinusExp) / (rate * rate);
  }
  return {parameters_.viscosity + yield * regularized, Tensor::Zero(), yield * slope};
}

StressResponse BinghamMohrCoulomb::evaluate(const Tensor& strainRate, double spin, double pressure,
                                            double dt, std::span<const double> history,
                                            std::span<double> updated) const {
  if (!parameters_.shearModulus) return viscoplastic(strainRate, pressure);
  // The elastic stress at the start of the step, turned with the material over the step.
  Tensor start;
  start << history[0], history[2], history[2], history[1];
  const double angle = spin * dt, c = std::cos(angle), s = std::sin(angle);
  Tensor rotation;
  rotation << c, -s, s, c;
  const Tensor rotated = rotation * start * rotation.transpose();
  const double G = *parameters_.shearModulus;
  const Tensor elastic = rotated + 2.0 * G * dt * strainRate;
  const Tensor trial = 2.0 * parameters_.viscosity * strainRate + elastic;
  if (std::sqrt(0.5 * trial.squaredNorm()) < yieldStress(pressure)) {
    updated[0] = elastic(0, 0);
    updated[1] = elastic(1, 1);
    updated[2] = elastic(0, 1);
    return {parameters_.viscosity + G * dt, rotated};
  }
  // Yielded: the elastic strain is released and the material flows (paper eq. 6).
  std::fill(updated.begin(), updated.end(), 0.0);
  return viscoplastic(strainRate, pressure);
}

}  // namespace pfem
