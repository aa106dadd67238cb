#pragma once
// The meshed volume (area, in 2D) of each material: what the volume audit reports, the
// volume correction feeds back on, and the remeshing changes.
#include <vector>

#include "core/CaseState.hpp"

namespace pfem {

// Area of each material: a triangle's area is shared among its particles' materials in
// proportion to how many of its particles carry each (wall nodes carry none).
std::vector<double> materialAreas(const Nodes& nodes, const std::vector<Triangle>& triangles);

}  // namespace pfem
