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

double BinghamMohrCoulomb::viscosity(const Tensor& strainRate, double pressure, double /*dt*/,
                                     std::span<const double> history,
                                     std::span<double> updated) const {
  std::copy(history.begin(), history.end(), updated.begin());
  const double n = parameters_.regularization;
  const double rate = shearRate(strainRate);
  // (1 - exp(-n g)) / g, written with expm1 so that it stays accurate as g -> 0 (limit n).
  const double regularized = n * rate > 1e-300 ? -std::expm1(-n * rate) / rate : n;
  return parameters_.viscosity + yieldStress(pressure) * regularized;
}

}  // namespace pfem
