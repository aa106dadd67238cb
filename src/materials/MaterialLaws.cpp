#include "materials/MaterialLaws.hpp"

#include <algorithm>

#include "core/InputError.hpp"

namespace pfem {

MaterialLaws::MaterialLaws(const TransportProperties& properties) {
  if (properties.materials.empty())
    throw InputError(SourceLocation{}, "phases", "expected at least one phase");
  for (const MaterialProperties& phase : properties.materials) {
    if (phase.law->isNonlinear())
      throw InputError(SourceLocation{}, phase.name + "/transportModel",
                       "transportModel " + phase.transportModel() + " (phase '" + phase.name +
                           "') is not implemented yet in the step solver; available: Newtonian");
    laws_.push_back(phase.law);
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
