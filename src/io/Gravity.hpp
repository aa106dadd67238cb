#pragma once
// constant/g: `value (0 -9.81);` or with dimensions `dimensions [0 1 -2 0 0 0 0];`, as in
// OpenFOAM's uniformDimensionedVectorField.
#include <cmath>
#include <filesystem>

#include "core/Vector.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

Vector readGravity(const Dictionary& dict);

// The unit vector against gravity, or zero when there is none: what "level" means for a
// free surface at rest.
inline Vector upwards(const Vector& gravity) {
  const double g = gravity.norm();
  return g > 0 && std::isfinite(g) ? Vector(-gravity / g) : Vector(Vector::Zero());
}

}  // namespace pfem
