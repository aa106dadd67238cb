#pragma once
// The constitutive law of one phase (doc/theory.md, "Materials"): an incompressible
// material with deviatoric stress tau = 2 eta D, D = sym(grad u), and an apparent viscosity
// eta(D, p, dt, history). One file per law (Newtonian, BinghamMohrCoulomb); each reads and
// checks its own keys in the phase's sub-dictionary of constant/transportProperties, and
// New() picks the law by the phase's `transportModel` through one name table.
//
// The interface is made for evaluation per element at every nonlinear iteration, inside the
// fixed-point loop that also updates the geometry, so that a pressure- and
// shear-rate-dependent law needs no loop of its own; a law with history (the elastic
// stress of an elastic phase, later a plastic strain) reads the particle's values at the
// start of the step and writes the updated ones, which the caller commits to the particles
// once, when the step has converged (a failed attempt leaves them as they were). Today the
// step solver evaluates the laws once per mesh and so accepts only laws whose viscosity is
// a constant (materials/MaterialLaws.hpp).
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/Vector.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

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

  // Apparent viscosity eta [Pa s] at the strain rate D [1/s], the pressure p [Pa] and the
  // step dt [s], from the history at the start of the step (historySize() values; empty
  // when there is none); writes the history at the end of the step into `updated`.
  virtual double viscosity(const Tensor& strainRate, double pressure, double dt,
                           std::span<const double> history, std::span<double> updated) const = 0;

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
