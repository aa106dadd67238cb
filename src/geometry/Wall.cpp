#include "geometry/Wall.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pfem {

const char* patchTypeName(PatchType type) {
  switch (type) {
    case PatchType::wall:
      return "wall";
  }
  return "unknown";
}

namespace {

int partsOf(double length, double spacing) {
  return std::max(1, int(std::ceil(length / spacing * (1.0 - 1e-9))));
}

// Appends the start and the interior nodes of [a, b] split into equal parts of at most h.
void appendEvenly(const Vector& a, const Vector& b, double spacing, std::vector<Vector>& nodes) {
  const int divisions = partsOf((b - a).norm(), spacing);
  for (int k = 0; k < divisions; ++k)
    nodes.push_back(a + (b - a) * (double(k) / double(divisions)));
}

}  // namespace

WallDiscretization discretizeWall(const Wall& wall, const std::vector<Vector>& throughPoints) {
  WallDiscretization result;
  const std::size_t segmentCount = wall.points.empty() ? 0 : wall.segmentCount();
  const double tolerance = 1e-6 * wall.spacing;
  for (std::size_t s = 0; s < segmentCount; ++s) {
    const Vector& a = wall.segmentStart(s);
    const Vector& b = wall.segmentEnd(s);
    const Vector ab = b - a;
    const double length = ab.norm();
    const int divisions = partsOf(length, wall.spacing);
    // The points on this segment that no regular node already holds, by their parameter.
    std::vector<std::pair<double, Vector>> cuts;
    for (const Vector& p : throughPoints) {
      const double t = (p - a).dot(ab) / (length * length);
      if (t * length <= tolerance || (1.0 - t) * length <= tolerance) continue;  // an end
      if ((a + t * ab - p).norm() > tolerance) continue;                         // off the wall
      const double nearestNode = std::round(t * divisions) / divisions;
      if ((a + nearestNode * ab - p).norm() <= tolerance) continue;
      cuts.emplace_back(t, p);
    }
    if (cuts.empty()) {
      // Each segment adds its start and its interior nodes; its end is the next one's start.
      appendEvenly(a, b, wall.spacing, result.nodes);
      continue;
    }
    std::sort(cuts.begin(), cuts.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    Vector start = a;
    for (const auto& [t, p] : cuts) {
      if ((p - start).norm() <= tolerance) continue;  // the same point twice
      appendEvenly(start, p, wall.spacing, result.nodes);
      start = p;
    }
    appendEvenly(start, b, wall.spacing, result.nodes);
  }
  if (!wall.closed && !wall.points.empty()) result.nodes.push_back(wall.points.back());
  const int n = int(result.nodes.size());
  const int segments = wall.closed ? n : n - 1;
  result.segments.reserve(std::max(0, segments));
  for (int i = 0; i < segments; ++i) result.segments.push_back({i, (i + 1) % n});
  return result;
}

}  // namespace pfem
