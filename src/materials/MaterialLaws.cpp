#include "materials/MaterialLaws.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/InputError.hpp"

namespace pfem {

MaterialLaws::MaterialLaws(const TransportProperties& properties) {
  if (properties.materials.empty())
    throw InputError(SourceLocation{}, "phases", "expected at least one phase");
  for (const MaterialProperties& phase : properties.materials) {
    if (phase.law->historySize() > 3)
      throw std::logic_error("MaterialLaws: the history of " + phase.transportModel() +
                             " does not fit Nodes::elasticStress");
    laws_.push_back(phase.law);
    anyNonlinear_ = anyNonlinear_ || laws_.back()->isNonlinear();
    anyHistory_ = anyHistory_ || laws_.back()->historySize() > 0;
    maxDensity_ = std::max(maxDensity_, laws_.back()->density());
  }
}

int MaterialLaws::index(const std::string& name) const {
  for (std::size_t k = 0; k < laws_.size(); ++k)
    if (laws_[k]->phaseName() == name) return static_cast<int>(k);
  return -1;
}

}  // namespace pfem
