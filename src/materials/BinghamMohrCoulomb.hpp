#pragma once
// Regularized Bingham fluid with a Mohr-Coulomb yield stress (the landslide; paper eq. 7-9,
// doc/theory.md "Materials"): tau = 2 eta D with
//   eta = mu + tau_y (1 - exp(-n |gdot|)) / |gdot|,   tau_y = c + max(p, 0) tan(phi),
// |gdot| = sqrt(2 D:D); at |gdot| -> 0, eta -> mu + n tau_y (finite). In simple shear this
// is tau_xy = mu gdot + tau_y (1 - exp(-n gdot)), the one-dimensional law of the paper's
// eq. 6 and 8 (its eq. 9 as printed would halve the yield stress with tau = 2 eta D).
//
//   landslide { transportModel BinghamMohrCoulomb; rho 1379; mu 1; phi 35; c 0; n 1000; G 1e6; }
//
// phi is the friction angle in degrees, c the cohesion [Pa], n the regularization [s], G the
// optional shear modulus [Pa] of the elastic phase (paper eq. 6).
//
// Elastic phase (doc/theory.md, "Elastic phase"). With G, the deviatoric elastic stress
// tau_e is the law's history (3 values: xx, yy, xy; Nodes::elasticStress). Below yield the
// material is viscoelastic, tau = 2 mu D + tau_e, with tau_e updated incrementally and
// objectively over the step,
//   tau_e^{n+1} = R tau_e^n R^T + 2 G dt D^{n+1},   R the rotation by the angle w dt,
// (the Jaumann rate integrated with the exact rotation of the spin w, so that a body that
// only turns keeps the magnitude of its stress). So in the step tau = 2 (mu + G dt) D +
// R tau_e^n R^T: a viscosity mu + G dt and a prestress. Where this trial stress reaches the
// yield stress, |tau| = sqrt(tau:tau / 2) >= tau_y (|tau| is tau_xy in simple shear), the
// material flows as the regularized Bingham fluid above and tau_e is released (zero), as
// the paper's eq. 6 has gamma_e = 0 once the yield stress is reached.
#include "materials/ConstitutiveLaw.hpp"

namespace pfem {

class BinghamMohrCoulomb final : public ConstitutiveLaw {
 public:
  static inline const std::string typeName = "BinghamMohrCoulomb";

  struct Parameters {
    double density = 0.0;                // rho [kg/m^3]
    double viscosity = 0.0;              // mu [Pa s]
    double frictionAngleDegrees = 0.0;   // phi
    double cohesion = 0.0;               // c [Pa]
    double regularization = 0.0;         // n [s]
    std::optional<double> shearModulus;  // G [Pa]; absent: no elastic phase
  };

  BinghamMohrCoulomb(std::string phase, const Parameters& parameters);
  // From the phase's sub-dictionary: InputError at the key for phi outside [0, 90), c < 0,
  // n <= 0, G <= 0, an unknown key, and what Newtonian refuses for rho and mu.
  static BinghamMohrCoulomb read(const std::string& phase, const Dictionary& dict);

  const std::string& model() const override { return typeName; }
  StressResponse evaluate(const Tensor& strainRate, double spin, double pressure, double dt,
                          std::span<const double> history,
                          std::span<double> updated) const override;
  bool isNonlinear() const override { return true; }
  int historySize() const override { return parameters_.shearModulus ? 3 : 0; }
  std::optional<double> shearModulus() const override { return parameters_.shearModulus; }
  const Parameters& parameters() const { return parameters_; }

  // tau_y = c + max(p, 0) tan(phi) [Pa].
  double yieldStress(double pressure) const;
  // The viscoplastic viscosity mu + tau_y (1 - exp(-n |gdot|)) / |gdot| [Pa s] and its
  // slope d eta / d|gdot|.
  StressResponse viscoplastic(const Tensor& strainRate, double pressure) const;

 private:
  Parameters parameters_;
  double tanPhi_;
};

}  // namespace pfem
