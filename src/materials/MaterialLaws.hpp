#pragma once
// The constitutive laws of a case, one per phase of constant/transportProperties, as the
// step solver asks for them: density and viscosity per material index.
#include <memory>
#include <vector>

#include "materials/ConstitutiveLaw.hpp"
#include "materials/TransportProperties.hpp"

namespace pfem {

class MaterialLaws {
 public:
  // InputError when there is no phase.
  explicit MaterialLaws(const TransportProperties& properties);

  std::size_t size() const { return laws_.size(); }
  const ConstitutiveLaw& operator[](std::size_t material) const { return *laws_[material]; }
  // Index of the phase called `name`, or -1.
  int index(const std::string& name) const;

  // Whether any law's viscosity depends on the state (then evaluated at every iteration).
  bool anyNonlinear() const { return anyNonlinear_; }
  // Whether any law has history (an elastic phase): Nodes::elasticStress is then in use.
  bool anyHistory() const { return anyHistory_; }
  double maxDensity() const { return maxDensity_; }

 private:
  std::vector<std::shared_ptr<const ConstitutiveLaw>> laws_;
  bool anyNonlinear_ = false;
  bool anyHistory_ = false;
  double maxDensity_ = 0.0;
};

}  // namespace pfem
