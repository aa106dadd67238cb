#include "geometry/Wall.hpp"

#include <algorithm>
#include <cmath>

namespace pfem {

const char* patchTypeName(PatchType type) {
  switch (type) {
    case PatchType::wall:
      return "wall";
  }
  return "unknown";
}

WallDiscretization discretizeWall(const Wall& wall) {
  WallDiscretization result;
  const std::size_t segmentCount = wall.points.empty() ? 0 : wall.segmentCount();
  for (std::size_t s = 0; s < segmentCount; ++s) {
    const Vector& a = wall.segmentStart(s);
    const Vector& b = wall.segmentEnd(s);
    const double parts = (b - a).norm() / wall.spacing;
    const int divisions = std::max(1, int(std::ceil(parts * (1.0 - 1e-9))));
    // Each segment adds its start and its interior nodes; its end is the next one's start.
    for (int k = 0; k < divisions; ++k)
      result.nodes.push_back(a + (b - a) * (double(k) / double(divisions)));
  }
  if (!wall.closed && !wall.points.empty()) result.nodes.push_back(wall.points.back());
  const int n = int(result.nodes.size());
  const int segments = wall.closed ? n : n - 1;
  result.segments.reserve(std::max(0, segments));
  for (int i = 0; i < segments; ++i) result.segments.push_back({i, (i + 1) % n});
  return result;
}

}  // namespace pfem
