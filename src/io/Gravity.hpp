#pragma once
// constant/g: `value (0 -9.81);` or with dimensions `dimensions [0 1 -2 0 0 0 0];`, as in
// OpenFOAM's uniformDimensionedVectorField.
#include <filesystem>

#include "core/Vector.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

Vector readGravity(const Dictionary& dict);

}  // namespace pfem
