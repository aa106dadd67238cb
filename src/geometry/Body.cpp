#include "geometry/Body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pfem {

namespace {

// The parameters [t0, t1] within [0, 1] of the part of the side [a, b] that runs along the
// segment [c, d] (both ends of which are within `tolerance` of the side's line), if any.
bool overlapAlong(const Vector& a, const Vector& b, const LineSegment& segment, double tolerance,
                  std::pair<double, double>& parameters) {
  const Vector ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  const double length = std::sqrt(lengthSquared);
  const Vector normal(-ab.y() / length, ab.x() / length);
  const Vector& c = segment[0];
  const Vector& d = segment[1];
  if (std::abs(normal.dot(c - a)) > tolerance || std::abs(normal.dot(d - a)) > tolerance)
    return false;
  const double tc = (c - a).dot(ab) / lengthSquared;
  const double td = (d - a).dot(ab) / lengthSquared;
  const double low = std::max(0.0, std::min(tc, td));
  const double high = std::min(1.0, std::max(tc, td));
  if ((high - low) * length <= tolerance) return false;
  parameters = {low, high};
  return true;
}

double distanceToSegments(const Vector& p, const std::vector<LineSegment>& segments) {
  double closest = INFINITY;
  for (const LineSegment& s : segments)
    closest = std::min(closest, distancePointSegment(p, s[0], s[1]));
  return closest;
}

// The particles of the free sides of `region` (see fillBody).
std::vector<Vector> boundaryLayer(const Polygon& region, double h,
                                  const std::vector<LineSegment>& walls,
                                  const std::vector<LineSegment>& earlierBodies) {
  const double tolerance = 1e-6 * h;
  std::vector<LineSegment> supports = walls;
  supports.insert(supports.end(), earlierBodies.begin(), earlierBodies.end());
  std::vector<Vector> layer;
  const std::size_t n = region.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector& a = region[i];
    const Vector& b = region[(i + 1) % n];
    if (a == b) continue;
    // The parts of the side that rest on a wall or on an earlier body, merged.
    std::vector<std::pair<double, double>> covered;
    std::pair<double, double> part;
    for (const LineSegment& s : supports)
      if (overlapAlong(a, b, s, tolerance, part)) covered.push_back(part);
    std::sort(covered.begin(), covered.end());
    std::vector<std::pair<double, double>> free;
    double reached = 0.0;
    for (const auto& [low, high] : covered) {
      if (low > reached) free.emplace_back(reached, low);
      reached = std::max(reached, high);
    }
    if (reached < 1.0) free.emplace_back(reached, 1.0);

    const double length = (b - a).norm();
    for (const auto& [t0, t1] : free) {
      const double freeLength = (t1 - t0) * length;
      if (freeLength <= tolerance) continue;
      const int parts = std::max(1, int(std::ceil(freeLength / h * (1.0 - 1e-9))));
      for (int k = 0; k < parts; ++k) {
        // A free part that starts inside the side starts where a support ends: a wall node
        // or an earlier body's particle is there. Its end is the next part's (or side's) start.
        if (k == 0 && (t0 > 0.0 || distanceToSegments(a, supports) <= tolerance)) continue;
        const Vector p = k == 0 ? a : Vector(a + (t0 + (t1 - t0) * double(k) / parts) * (b - a));
        if (distanceToSegments(p, walls) < 0.25 * h) continue;
        layer.push_back(p);
      }
    }
  }
  return layer;
}

}  // namespace

std::vector<Vector> fillBody(const Polygon& region, double spacing,
                             const std::vector<LineSegment>& walls,
                             const std::vector<LineSegment>& earlierBodies) {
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

  // 0: not a particle, 1: inside, 2: a particle of the boundary layer that is this point.
  std::vector<std::uint8_t> kind(std::size_t(nx * ny), 1);
  std::vector<LineSegment> keepAwayFrom = walls;
  keepAwayFrom.insert(keepAwayFrom.end(), earlierBodies.begin(), earlierBodies.end());
  for (std::size_t k = 0; k < region.size(); ++k)
    keepAwayFrom.push_back({region[k], region[(k + 1) % region.size()]});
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
          kind[std::size_t(j * nx + i)] = 0;
  }
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i) {
      std::uint8_t& k = kind[std::size_t(j * nx + i)];
      if (k && locatePoint(point(i, j), region, 1e-9 * h) != PointLocation::inside) k = 0;
    }

  // The boundary layer; its particles that are lattice points take the lattice's
  // coordinates and place in the order.
  std::vector<Vector> offLattice;
  for (const Vector& p : boundaryLayer(region, h, walls, earlierBodies)) {
    const double fi = std::round((p.x() - origin.x()) / h);
    const double fj = std::round((p.y() - origin.y()) / h);
    if (fi >= 0 && fj >= 0 && fi < double(nx) && fj < double(ny)) {
      const std::int64_t i = std::int64_t(fi), j = std::int64_t(fj);
      if ((point(i, j) - p).norm() <= 1e-9 * h) {
        kind[std::size_t(j * nx + i)] = 2;
        continue;
      }
    }
    offLattice.push_back(p);
  }

  std::vector<Vector> particles;
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i)
      if (kind[std::size_t(j * nx + i)]) particles.push_back(point(i, j));
  particles.insert(particles.end(), offLattice.begin(), offLattice.end());
  return particles;
}

}  // namespace pfem
