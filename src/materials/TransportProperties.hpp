#pragma once
// constant/transportProperties: the phases of a case and the constitutive law of each.
//
//   phases (water landslide);
//   water     { transportModel Newtonian; rho [1 -3 0 0 0 0 0] 1000; mu [1 -1 -1 0 0 0 0] 1e-3; }
//   landslide { transportModel BinghamMohrCoulomb; rho 1379; mu 1; phi 35; c 0; n 1000; G 1e6; }
//
// This file reads the phases; each law reads and checks its own keys (materials/Newtonian.hpp,
// materials/BinghamMohrCoulomb.hpp), picked by transportModel (ConstitutiveLaw::New).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/Dictionary.hpp"
#include "materials/ConstitutiveLaw.hpp"

namespace pfem {

struct MaterialProperties {
  std::string name;                            // the phase name
  std::shared_ptr<const ConstitutiveLaw> law;  // from its transportModel
  std::optional<double> shearModulus;          // law->shearModulus(): G of an elastic phase

  const std::string& transportModel() const { return law->model(); }
};

struct TransportProperties {
  std::vector<MaterialProperties> materials;  // in the order of `phases`

  // InputError for no phases, a phase listed twice or without its sub-dictionary, a
  // sub-dictionary that is no phase, and whatever the phase's law refuses.
  static TransportProperties read(const Dictionary& dict);
  // One Newtonian phase, for cases built in code (the tests' and benchmarks' lattices).
  static TransportProperties newtonian(const std::string& name, double rho, double mu);
  // Index of a phase by name, or -1.
  int index(const std::string& name) const;
  std::vector<std::string> names() const;
};

}  // namespace pfem
