#include "mesh/RemeshingControls.hpp"

#include <cmath>

namespace pfem {

double readAlpha(const Dictionary& dict, const std::string& key, double fallback) {
  const double alpha = dict.getOrDefault<double>(key, fallback);
  if (!(alpha > 0)) dict.error(key, "expected a positive number, found " + std::to_string(alpha));
  if (alpha < 1.0 / std::sqrt(2.0))
    dict.error(key, "alpha below 1/sqrt(2) rejects even the triangles of a square lattice");
  return alpha;
}

}  // namespace pfem
