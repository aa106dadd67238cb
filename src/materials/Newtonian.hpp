#pragma once
// Newtonian fluid (water): tau = 2 mu D, so eta = mu whatever the strain rate and pressure.
//
//   water { transportModel Newtonian; rho [1 -3 0 0 0 0 0] 1000; mu [1 -1 -1 0 0 0 0] 1e-3; }
#include "materials/ConstitutiveLaw.hpp"

namespace pfem {

class Newtonian final : public ConstitutiveLaw {
 public:
  static inline const std::string typeName = "Newtonian";

  // InputError (key path "<phase>/rho" or "<phase>/mu") when rho <= 0 or mu < 0.
  Newtonian(std::string phase, double density, double dynamicViscosity);
  // From the phase's sub-dictionary: only transportModel, rho and mu.
  static Newtonian read(const std::string& phase, const Dictionary& dict);

  const std::string& model() const override { return typeName; }
  StressResponse evaluate(const Tensor& /*strainRate*/, double /*spin*/, double /*pressure*/,
                          double /*dt*/, std::span<const double> /*history*/,
                          std::span<double> /*updated*/) const override {
    return {mu_};
  }
  bool isNonlinear() const override { return false; }
  double dynamicViscosity() const { return mu_; }

 private:
  double mu_;
};

}  // namespace pfem
