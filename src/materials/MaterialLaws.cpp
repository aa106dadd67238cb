#include "materials/MaterialLaws.hpp"

#include <algorithm>

#include "core/InputError.hpp"
#include "materials/Newtonian.hpp"

namespace pfem {

std::unique_ptr<ViscosityModel> makeViscosityModel(const MaterialProperties& phase) {
  if (phase.transportModel == "Newtonian")
    return std::make_unique<Newtonian>(phase.name, phase.rho, phase.mu);
  if (phase.transportModel == "BinghamMohrCoulomb")
    throw InputError(SourceLocation{}, phase.name + "/transportModel",
                     "transportModel BinghamMohrCoulomb (phase '" + phase.name +
                         "') is not implemented yet; available: Newtonian");
  throw InputError(SourceLocation{}, phase.name + "/transportModel",
                   "unknown transportModel '" + phase.transportModel +
                       "'; expected Newtonian or BinghamMohrCoulomb");
}

MaterialLaws::MaterialLaws(const TransportProperties& properties) {
  if (properties.materials.empty())
    throw InputError(SourceLocation{}, "phases", "expected at least one phase");
  for (const MaterialProperties& phase : properties.materials) {
    laws_.push_back(makeViscosityModel(phase));
    anyNonlinear_ = anyNonlinear_ || laws_.back()->isNonlinear();
    maxDensity_ = std::max(maxDensity_, laws_.back()->density());
  }
}

int MaterialLaws::index(const std::string& name) const {
  for (std::size_t k = 0; k < laws_.size(); ++k)
    if (laws_[k]->phaseName() == name) return static_cast<int>(k);
  return -1;
}

}  // namespace pfem
