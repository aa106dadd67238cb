#include "materials/TransportProperties.hpp"

#include <algorithm>

#include "materials/Newtonian.hpp"

namespace pfem {

namespace {

MaterialProperties propertiesOf(std::shared_ptr<const ConstitutiveLaw> law) {
  MaterialProperties m;
  m.name = law->phaseName();
  m.shearModulus = law->shearModulus();
  m.law = std::move(law);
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
    properties.materials.push_back(propertiesOf(ConstitutiveLaw::New(phase, dict.subDict(phase))));
  }
  return properties;
}

TransportProperties TransportProperties::newtonian(const std::string& name, double rho, double mu) {
  return TransportProperties{{propertiesOf(std::make_shared<Newtonian>(name, rho, mu))}};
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
