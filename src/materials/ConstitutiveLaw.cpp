#include "materials/ConstitutiveLaw.hpp"

#include <cmath>
#include <sstream>

#include "io/NameTable.hpp"
#include "materials/BinghamMohrCoulomb.hpp"
#include "materials/Newtonian.hpp"

namespace pfem {

namespace {

using Reader = std::unique_ptr<ConstitutiveLaw> (*)(const std::string& phase, const Dictionary&);

template <class Law>
std::unique_ptr<ConstitutiveLaw> read(const std::string& phase, const Dictionary& dict) {
  return std::make_unique<Law>(Law::read(phase, dict));
}

const NameTable<Reader>& laws() {
  static const NameTable<Reader> table("transportModel",
                                       {{Newtonian::typeName, &read<Newtonian>},
                                        {BinghamMohrCoulomb::typeName, &read<BinghamMohrCoulomb>}});
  return table;
}

std::string number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

}  // namespace

std::unique_ptr<ConstitutiveLaw> ConstitutiveLaw::New(const std::string& phase,
                                                      const Dictionary& dict) {
  return laws().select(dict, "transportModel")(phase, dict);
}

const std::vector<std::string>& ConstitutiveLaw::models() { return laws().names(); }

double ConstitutiveLaw::readDensity(const Dictionary& dict) {
  const double rho = dict.getDimensioned("rho", dimensions::density);
  if (!(rho > 0.0)) dict.error("rho", "the density must be > 0 [kg/m^3], found " + number(rho));
  return rho;
}

double ConstitutiveLaw::readViscosity(const Dictionary& dict) {
  const double mu = dict.getDimensioned("mu", dimensions::dynamicViscosity);
  if (!(mu >= 0.0))
    dict.error("mu", "the dynamic viscosity must be >= 0 [Pa s], found " + number(mu));
  return mu;
}

}  // namespace pfem
