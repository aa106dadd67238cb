#pragma once
// The constitutive law of one phase (doc/theory.md, "Materials"): an incompressible
// material with deviatoric stress tau = 2 eta D, D = sym(grad u), and an apparent viscosity
// eta(D, p, dt, history). One file per law (Newtonian, BinghamMohrCoulomb); each reads and
// checks its own keys in the phase's sub-dictionary of constant/transportProperties, and
// New() picks the law by the phase's `transportModel` through one name table.
//
// The interface is made for evaluation per element at every nonlinear iteration, inside the
// fixed-point loop that also updates the geometry (solve/PfemStepSolver), so that a
// pressure- and shear-rate-dependent law needs no loop of its own. A law with history (the
// elastic stress of an elastic phase, later a plastic strain) reads the particle's values
// at the start of the step and writes the updated ones, which the caller commits to the
// particles once, when the step has converged (a failed attempt leaves them as they were).
// A water-only scene pays nothing: a law that is not isNonlinear() is evaluated once per
// mesh and no strain rate is ever computed for it.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/Vector.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

// The deviatoric stress a law gives for one element: tau = 2 viscosity D + prestress.
// viscositySlope, d eta / d|gdot| at the evaluated state, gives the step solver the
// tangent of the stress, d tau = 2 eta dD + 2 eta' d|gdot| D, for the matrix of its
// fixed-point map (fem/P1Element.hpp: addViscousTangent); zero for a constant viscosity.
struct StressResponse {
  double viscosity = 0.0;             // eta [Pa s]
  Tensor prestress = Tensor::Zero();  // [Pa]: the elastic stress carried over, or zero
  double viscositySlope = 0.0;        // d eta / d|gdot| [Pa s^2]
};

class ConstitutiveLaw {
 public:
  virtual ~ConstitutiveLaw() = default;

  // The law of phase `phase` from its sub-dictionary, by its transportModel; InputError
  // (key path "<phase>/<key>") for an unknown model, an unknown key or a bad value.
  static std::unique_ptr<ConstitutiveLaw> New(const std::string& phase, const Dictionary& dict);
  // The transportModel names New() knows.
  static const std::vector<std::string>& models();

  const std::string& phaseName() const { return phaseName_; }
  virtual const std::string& model() const = 0;  // its transportModel name
  double density() const { return density_; }    // [kg/m^3]

  // The deviatoric stress of the step, tau = 2 eta D + prestress (D = strainRate [1/s],
  // linear in the unknown velocity; the prestress does not depend on it), at the pressure
  // p [Pa], the spin w = (du_y/dx - du_x/dy)/2 [1/s] and the step dt [s], from the history
  // at the start of the step (historySize() values; empty when there is none); writes the
  // history at the end of the step into `updated`. With dt = 0 (post-processing a written
  // state) it gives the stress of that state.
  virtual StressResponse evaluate(const Tensor& strainRate, double spin, double pressure, double dt,
                                  std::span<const double> history,
                                  std::span<double> updated) const = 0;
  // evaluate()'s viscosity for a law without history (a convenience of tests and tools).
  double viscosity(const Tensor& strainRate, double pressure) const {
    return evaluate(strainRate, 0.0, pressure, 0.0, {}, {}).viscosity;
  }

  // False when viscosity() is a constant: the step solver then evaluates it once per mesh
  // and never computes strain rates (a water-only scene pays nothing for other laws).
  virtual bool isNonlinear() const = 0;
  // Values of history per particle (0: none).
  virtual int historySize() const { return 0; }
  // Shear modulus G of an elastic phase (paper eq. 6), whose deviatoric elastic stress is
  // the history (Nodes::elasticStress); nullopt when there is none.
  virtual std::optional<double> shearModulus() const { return std::nullopt; }

 protected:
  ConstitutiveLaw(std::string phaseName, double density)
      : phaseName_(std::move(phaseName)), density_(density) {}
  // The density `rho` of `dict`: InputError unless > 0 [kg/m^3].
  static double readDensity(const Dictionary& dict);
  // The dynamic viscosity `mu` of `dict`: InputError unless >= 0 [Pa s].
  static double readViscosity(const Dictionary& dict);

 private:
  std::string phaseName_;
  double density_;
};

}  // namespace pfem
