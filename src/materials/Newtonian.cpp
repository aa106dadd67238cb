#include "materials/Newtonian.hpp"

#include <cmath>

#include "core/InputError.hpp"

namespace pfem {

Newtonian::Newtonian(std::string phaseName, double density, double dynamicViscosity)
    : phaseName_(std::move(phaseName)), density_(density), mu_(dynamicViscosity) {
  if (!(density_ > 0) || !std::isfinite(density_))
    throw InputError(SourceLocation{}, phaseName_ + "/rho",
                     "expected a positive density, found " + std::to_string(density_));
  if (!(mu_ >= 0) || !std::isfinite(mu_))
    throw InputError(SourceLocation{}, phaseName_ + "/mu",
                     "expected a viscosity >= 0, found " + std::to_string(mu_));
}

}  // namespace pfem
