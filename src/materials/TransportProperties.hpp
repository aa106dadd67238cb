#pragma once
// constant/transportProperties: the phases of a case and their parameters.
//
//   phases (water landslide);
//   water     { transportModel Newtonian; rho [1 -3 0 0 0 0 0] 1000; mu [1 -1 -1 0 0 0 0] 1e-3; }
//   landslide { transportModel BinghamMohrCoulomb; rho 1379; mu 1; phi 35; c 0; n 1000; G 1e6; }
//
// phi is the friction angle in degrees, c the cohesion [Pa], n the regularization
// exponent [s] of paper eq. 9, G the optional shear modulus [Pa] of the elastic phase.
// Unknown keys, unknown transport models, rho <= 0, mu < 0, phi outside [0, 90), c < 0,
// n <= 0, G <= 0 are InputErrors.
#include <optional>
#include <string>
#include <vector>

#include "io/Dictionary.hpp"

namespace pfem {

struct MaterialProperties {
  std::string name;                    // the phase name
  std::string transportModel;          // "Newtonian" or "BinghamMohrCoulomb"
  double rho = 0.0;                    // density [kg/m^3]
  double mu = 0.0;                     // dynamic viscosity [Pa s]
  double frictionAngleDegrees = 0.0;   // phi
  double cohesion = 0.0;               // c [Pa]
  double regularization = 0.0;         // n [s]
  std::optional<double> shearModulus;  // G [Pa]; absent: no elastic phase
};

struct TransportProperties {
  std::vector<MaterialProperties> materials;  // in the order of `phases`

  static TransportProperties read(const Dictionary& dict);
  // One Newtonian phase, for cases built in code (the tests' and benchmarks' lattices).
  static TransportProperties newtonian(const std::string& name, double rho, double mu);
  // Index of a phase by name, or -1.
  int index(const std::string& name) const;
  std::vector<std::string> names() const;
};

}  // namespace pfem
