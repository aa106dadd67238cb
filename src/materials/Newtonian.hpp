#pragma once
// Newtonian fluid (water): tau = 2 mu D, so eta = mu whatever the shear rate and pressure.
#include "materials/ViscosityModel.hpp"

namespace pfem {

class Newtonian final : public ViscosityModel {
 public:
  // InputError (key path "<phase>/rho" or "<phase>/mu") when rho <= 0 or mu < 0.
  Newtonian(std::string phaseName, double density, double dynamicViscosity);

  const std::string& phaseName() const override { return phaseName_; }
  double density() const override { return density_; }
  double viscosity(double /*shearRate*/, double /*pressure*/) const override { return mu_; }
  bool isNonlinear() const override { return false; }

 private:
  std::string phaseName_;
  double density_;
  double mu_;
};

}  // namespace pfem
