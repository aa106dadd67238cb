#include "materials/Newtonian.hpp"

#include <cmath>

#include "core/InputError.hpp"

namespace pfem {

Newtonian::Newtonian(std::string phase, double density, double dynamicViscosity)
    : ConstitutiveLaw(std::move(phase), density), mu_(dynamicViscosity) {
  if (!(density > 0) || !std::isfinite(density))
    throw InputError(SourceLocation{}, phaseName() + "/rho",
                     "expected a positive density, found " + std::to_string(density));
  if (!(mu_ >= 0) || !std::isfinite(mu_))
    throw InputError(SourceLocation{}, phaseName() + "/mu",
                     "expected a viscosity >= 0, found " + std::to_string(mu_));
}

Newtonian Newtonian::read(const std::string& phase, const Dictionary& dict) {
  // A friction angle given to water is a mistake worth reporting, not a value to ignore.
  dict.checkKeys({"transportModel", "rho", "mu"});
  const double rho = readDensity(dict);
  return Newtonian(phase, rho, readViscosity(dict));
}

}  // namespace pfem
