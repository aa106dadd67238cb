#pragma once
// The constitutive laws of a case, one per phase of constant/transportProperties, built by
// transportModel name. The step solver asks it for density and viscosity per material index.
#include <memory>
#include <vector>

#include "materials/TransportProperties.hpp"
#include "materials/ViscosityModel.hpp"

namespace pfem {

// One law from its phase's properties. InputError (key path "<phase>/transportModel") for
// a model that is not available.
std::unique_ptr<ViscosityModel> makeViscosityModel(const MaterialProperties& phase);

class MaterialLaws {
 public:
  explicit MaterialLaws(const TransportProperties& properties);

  std::size_t size() const { return laws_.size(); }
  const ViscosityModel& operator[](std::size_t material) const { return *laws_[material]; }
  // Index of the phase called `name`, or -1.
  int index(const std::string& name) const;

  bool anyNonlinear() const { return anyNonlinear_; }
  double maxDensity() const { return maxDensity_; }

 private:
  std::vector<std::unique_ptr<ViscosityModel>> laws_;
  bool anyNonlinear_ = false;
  double maxDensity_ = 0.0;
};

}  // namespace pfem
