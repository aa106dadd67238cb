#pragma once
// The constitutive law of one phase as the step solver sees it (DESIGN.md section 4): an
// incompressible fluid with deviatoric stress tau = 2 eta D, D = sym(grad u), and an
// apparent viscosity eta(|gdot|, p), |gdot| = sqrt(2 D:D). The step solver evaluates eta
// once per element and iteration, inside the same fixed-point loop that updates the
// geometry (DESIGN.md section 5, step 2), so a pressure- and shear-rate-dependent law
// (BinghamMohrCoulomb, paper eq. 9) needs no loop of its own.
#include <optional>
#include <string>

namespace pfem {

class ViscosityModel {
 public:
  virtual ~ViscosityModel() = default;

  virtual const std::string& phaseName() const = 0;
  virtual double density() const = 0;  // [kg/m^3]

  // Apparent viscosity [Pa s] at the shear rate |gdot| [1/s] and the pressure p [Pa].
  virtual double viscosity(double shearRate, double pressure) const = 0;

  // False when viscosity() is a constant: the step solver then evaluates it once per mesh
  // and never recomputes shear rates (a water-only scene pays nothing for non-Newtonian
  // laws, DESIGN.md section 5).
  virtual bool isNonlinear() const = 0;

  // Shear modulus G of an elastic phase (paper eq. 6), whose deviatoric elastic stress is a
  // per-particle history variable (Nodes::elasticStress); nullopt when there is none.
  virtual std::optional<double> shearModulus() const { return std::nullopt; }
};

}  // namespace pfem
