#include "materials/ElementMaterial.hpp"

#include <stdexcept>

namespace pfem {

double elementDensity(std::span<const int> laws, std::span<const double> densities) {
  const std::size_t count = laws.size();
  if (count == 0 || densities.size() != count)
    throw std::logic_error("elementDensity: one density per particle, at least one particle");
  bool mixed = false;
  for (std::size_t k = 1; k < count; ++k) mixed = mixed || laws[k] != laws[0];
  if (!mixed) {  // one material: the mean of its particles, as it always was
    double sum = 0.0;
    for (double rho : densities) sum += rho;
    return sum / count;
  }
  double sum = 0.0;
  int materials = 0;
  for (std::size_t k = 0; k < count; ++k) {
    bool seen = false;
    for (std::size_t j = 0; j < k; ++j) seen = seen || laws[j] == laws[k];
    if (seen) continue;
    sum += densities[k];
    ++materials;
  }
  return sum / materials;
}

StressResponse elementStress(std::span<const int> laws, std::span<const StressResponse> responses) {
  const std::size_t count = laws.size();
  if (count == 0 || responses.size() != count)
    throw std::logic_error("elementStress: one response per particle, at least one particle");
  int majority = -1;
  for (std::size_t k = 0; k < count && majority < 0; ++k) {
    std::size_t same = 0;
    for (std::size_t j = 0; j < count; ++j) same += laws[j] == laws[k];
    if (2 * same > count) majority = laws[k];
  }
  StressResponse sum{0.0, Tensor::Zero()};
  int taken = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (majority >= 0 && laws[k] != majority) continue;
    sum.viscosity += responses[k].viscosity;
    sum.prestress += responses[k].prestress;
    sum.viscositySlope += responses[k].viscositySlope;
    ++taken;
  }
  if (taken == 1) return sum;  // exactly the one law's value (no division round-off)
  sum.viscosity /= taken;
  sum.prestress /= taken;
  sum.viscositySlope /= taken;
  return sum;
}

}  // namespace pfem
