#include "materials/TransportProperties.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pfem {

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

std::string number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

const std::vector<std::string> transportModels{"Newtonian", "BinghamMohrCoulomb"};

MaterialProperties readPhase(const Dictionary& dict, const std::string& name) {
  MaterialProperties m;
  m.name = name;
  m.transportModel = dict.get<std::string>("transportModel");
  if (std::find(transportModels.begin(), transportModels.end(), m.transportModel) ==
      transportModels.end())
    dict.error("transportModel", "unknown transport model '" + m.transportModel +
                                     "'; the known models are (" + joined(transportModels) + ")");
  const bool bingham = m.transportModel == "BinghamMohrCoulomb";
  // Each model reads only its own parameters: a friction angle given to water is a
  // mistake worth reporting, not a value to ignore.
  if (bingham)
    dict.checkKeys({"transportModel", "rho", "mu", "phi", "c", "n", "G"});
  else
    dict.checkKeys({"transportModel", "rho", "mu"});

  m.rho = dict.getDimensioned("rho", dimensions::density);
  if (!(m.rho > 0.0)) dict.error("rho", "the density must be > 0 [kg/m^3], found " + number(m.rho));
  m.mu = dict.getDimensioned("mu", dimensions::dynamicViscosity);
  if (!(m.mu >= 0.0))
    dict.error("mu", "the dynamic viscosity must be >= 0 [Pa s], found " + number(m.mu));
  if (!bingham) return m;

  // Paper eq. 8-9: tau_y = c + p tan(phi), regularized with (1 - exp(-n |gdot|)).
  m.frictionAngleDegrees = dict.getDimensioned("phi", dimensions::dimless);
  if (!(m.frictionAngleDegrees >= 0.0 && m.frictionAngleDegrees < 90.0))
    dict.error("phi", "the friction angle must be in [0, 90) degrees, found " +
                          number(m.frictionAngleDegrees));
  m.cohesion = dict.getDimensioned("c", dimensions::pressure);
  if (!(m.cohesion >= 0.0))
    dict.error("c", "the cohesion must be >= 0 [Pa], found " + number(m.cohesion));
  m.regularization = dict.getDimensioned("n", dimensions::time);
  if (!(m.regularization > 0.0))
    dict.error("n",
               "the regularization exponent must be > 0 [s], found " + number(m.regularization));
  if (dict.found("G")) {
    const double G = dict.getDimensioned("G", dimensions::pressure);
    if (!(G > 0.0)) dict.error("G", "the shear modulus must be > 0 [Pa], found " + number(G));
    m.shearModulus = G;
  }
  return m;
}

}  // namespace

TransportProperties TransportProperties::read(const Dictionary& dict) {
  const std::vector<std::string> phases = dict.get<std::vector<std::string>>("phases");
  if (phases.empty()) dict.error("phases", "no phases: list at least one, e.g. (water)");
  for (std::size_t i = 0; i < phases.size(); ++i)
    if (std::find(phases.begin(), phases.begin() + long(i), phases[i]) != phases.begin() + long(i))
      dict.error("phases", "phase '" + phases[i] + "' is listed twice");

  std::vector<std::string> allowed{"phases"};
  allowed.insert(allowed.end(), phases.begin(), phases.end());
  dict.checkKeys(allowed);

  TransportProperties properties;
  for (const std::string& phase : phases) {
    if (!dict.isDict(phase))
      dict.error(dict.found(phase) ? phase : "phases",
                 "phase '" + phase + "' needs a sub-dictionary '" + phase +
                     " { transportModel ...; rho ...; mu ...; }'");
    properties.materials.push_back(readPhase(dict.subDict(phase), phase));
  }
  return properties;
}

TransportProperties TransportProperties::newtonian(const std::string& name, double rho, double mu) {
  MaterialProperties m;
  m.name = name;
  m.transportModel = "Newtonian";
  m.rho = rho;
  m.mu = mu;
  return TransportProperties{{m}};
}

int TransportProperties::index(const std::string& name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return int(i);
  return -1;
}

std::vector<std::string> TransportProperties::names() const {
  std::vector<std::string> result;
  result.reserve(materials.size());
  for (const MaterialProperties& m : materials) result.push_back(m.name);
  return result;
}

}  // namespace pfem
