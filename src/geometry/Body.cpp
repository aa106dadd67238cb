#include "geometry/Body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pfem {

std::vector<Vector> fillWithLattice(const Polygon& region, double spacing,
                                    const std::vector<LineSegment>& keepAwayFrom) {
  const double h = spacing;
  const BoundingBox box = boundingBox(region);
  const Vector origin = box.min;
  // Points up to (and, within rounding, on) the box's maximum side.
  auto countAlong = [&](double length) {
    return std::int64_t(std::floor(length / h * (1.0 + 1e-9) + 1e-9)) + 1;
  };
  const std::int64_t nx = countAlong(box.max.x() - box.min.x());
  const std::int64_t ny = countAlong(box.max.y() - box.min.y());
  auto point = [&](std::int64_t i, std::int64_t j) {
    return Vector(origin.x() + double(i) * h, origin.y() + double(j) * h);
  };

  std::vector<std::uint8_t> keep(std::size_t(nx * ny), 1);
  // Distance to the segments: visit only the lattice points in each segment's box grown
  // by h/2, so a long wall costs one strip of the lattice, not all of it.
  const double keepAwayDistance = 0.5 * h * (1.0 - 1e-9);
  for (const LineSegment& segment : keepAwayFrom) {
    const BoundingBox reach = boundingBox({segment[0], segment[1]});
    const std::int64_t i0 = std::max<std::int64_t>(
        0, std::int64_t(std::ceil((reach.min.x() - 0.5 * h - origin.x()) / h)));
    const std::int64_t i1 = std::min<std::int64_t>(
        nx - 1, std::int64_t(std::floor((reach.max.x() + 0.5 * h - origin.x()) / h)));
    const std::int64_t j0 = std::max<std::int64_t>(
        0, std::int64_t(std::ceil((reach.min.y() - 0.5 * h - origin.y()) / h)));
    const std::int64_t j1 = std::min<std::int64_t>(
        ny - 1, std::int64_t(std::floor((reach.max.y() + 0.5 * h - origin.y()) / h)));
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i)
        if (distancePointSegment(point(i, j), segment[0], segment[1]) < keepAwayDistance)
          keep[std::size_t(j * nx + i)] = 0;
  }

  std::vector<Vector> particles;
  particles.reserve(keep.size());
  const double boundaryTolerance = 1e-9 * h;
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i) {
      if (!keep[std::size_t(j * nx + i)]) continue;
      const Vector p = point(i, j);
      if (locatePoint(p, region, boundaryTolerance) != PointLocation::outside)
        particles.push_back(p);
    }
  return particles;
}

}  // namespace pfem
