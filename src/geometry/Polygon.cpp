#include "geometry/Polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfem {

namespace {

// > 0 if c lies left of the line a -> b, < 0 if right, 0 if on it.
double orientation(const Vector& a, const Vector& b, const Vector& c) {
  return cross(b - a, c - a);
}

int sign(double value) { return (value > 0.0) - (value < 0.0); }

// c is known to be collinear with [a, b]: is it within the segment's box?
bool withinSegmentBox(const Vector& a, const Vector& b, const Vector& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

bool pointInTriangleInclusive(const Vector& p, const Vector& a, const Vector& b, const Vector& c) {
  // a, b, c counter-clockwise.
  return orientation(a, b, p) >= 0.0 && orientation(b, c, p) >= 0.0 && orientation(c, a, p) >= 0.0;
}

// Separating-axis test for two convex point sets (vertices in order). They overlap when
// the projections on every edge normal of both overlap by more than `tolerance`.
template <std::size_t N, std::size_t M>
bool convexSetsOverlap(const std::array<Vector, N>& first, const std::array<Vector, M>& second,
                       double tolerance) {
  auto separatedAlongEdgesOf = [&](const auto& shape) {
    for (std::size_t i = 0; i < shape.size(); ++i) {
      const Vector edge = shape[(i + 1) % shape.size()] - shape[i];
      const double length = edge.norm();
      if (length == 0.0) continue;
      const Vector normal(-edge.y() / length, edge.x() / length);
      double min1 = std::numeric_limits<double>::infinity(), max1 = -min1;
      double min2 = min1, max2 = -min1;
      for (const Vector& p : first) {
        min1 = std::min(min1, normal.dot(p));
        max1 = std::max(max1, normal.dot(p));
      }
      for (const Vector& p : second) {
        min2 = std::min(min2, normal.dot(p));
        max2 = std::max(max2, normal.dot(p));
      }
      if (max1 <= min2 + tolerance || max2 <= min1 + tolerance) return true;
    }
    return false;
  };
  return !separatedAlongEdgesOf(first) && !separatedAlongEdgesOf(second);
}

}  // namespace

double signedArea(const Polygon& polygon) {
  double twiceArea = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) twiceArea += cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twiceArea;
}

double polygonArea(const Polygon& polygon) { return std::abs(signedArea(polygon)); }

BoundingBox boundingBox(const std::vector<Vector>& points) {
  BoundingBox box;
  if (points.empty()) return box;
  box.min = box.max = points.front();
  for (const Vector& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

Vector closestPointOnSegment(const Vector& p, const Vector& a, const Vector& b) {
  const Vector ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  if (lengthSquared == 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / lengthSquared, 0.0, 1.0);
  return a + t * ab;
}

double distancePointSegment(const Vector& p, const Vector& a, const Vector& b) {
  return (p - closestPointOnSegment(p, a, b)).norm();
}

bool segmentsIntersect(const Vector& a, const Vector& b, const Vector& c, const Vector& d) {
  const int o1 = sign(orientation(a, b, c));
  const int o2 = sign(orientation(a, b, d));
  const int o3 = sign(orientation(c, d, a));
  const int o4 = sign(orientation(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  return (o1 == 0 && withinSegmentBox(a, b, c)) || (o2 == 0 && withinSegmentBox(a, b, d)) ||
         (o3 == 0 && withinSegmentBox(c, d, a)) || (o4 == 0 && withinSegmentBox(c, d, b));
}

PointLocation locatePoint(const Vector& p, const Polygon& polygon, double tolerance) {
  const std::size_t n = polygon.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vector& vi = polygon[i];
    const Vector& vj = polygon[j];
    if (distancePointSegment(p, vj, vi) <= tolerance) return PointLocation::boundary;
    if ((vi.y() > p.y()) != (vj.y() > p.y()) &&
        p.x() < (vj.x() - vi.x()) * (p.y() - vi.y()) / (vj.y() - vi.y()) + vi.x())
      inside = !inside;
  }
  return inside ? PointLocation::inside : PointLocation::outside;
}

std::optional<std::pair<int, int>> findSelfIntersection(const Polygon& polygon) {
  const int n = int(polygon.size());
  auto start = [&](int i) -> const Vector& { return polygon[i]; };
  auto end = [&](int i) -> const Vector& { return polygon[(i + 1) % n]; };
  for (int i = 0; i < n; ++i)
    if (start(i) == end(i)) return std::make_pair(i, i);
  // Neighbouring edges share a vertex; they meet elsewhere only if they fold back.
  for (int i = 0; i < n; ++i) {
    const int next = (i + 1) % n;
    const Vector d1 = end(i) - start(i), d2 = end(next) - start(next);
    if (cross(d1, d2) == 0.0 && d1.dot(d2) < 0.0)
      return std::make_pair(std::min(i, next), std::max(i, next));
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing vertex
      if (segmentsIntersect(start(i), end(i), start(j), end(j))) return std::make_pair(i, j);
    }
  return std::nullopt;
}

std::vector<std::array<Vector, 3>> triangulatePolygon(const Polygon& polygon) {
  std::vector<Vector> v = polygon;
  if (signedArea(v) < 0.0) std::reverse(v.begin(), v.end());
  std::vector<std::array<Vector, 3>> triangles;
  if (v.size() < 3) return triangles;
  triangles.reserve(v.size() - 2);

  std::vector<int> remaining(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) remaining[i] = int(i);
  auto turn = [&](std::size_t k) {
    const std::size_t m = remaining.size();
    const Vector& a = v[remaining[(k + m - 1) % m]];
    const Vector& b = v[remaining[k]];
    const Vector& c = v[remaining[(k + 1) % m]];
    return cross(b - a, c - b);
  };
  auto collinear = [&](std::size_t k) {
    const std::size_t m = remaining.size();
    const Vector& a = v[remaining[(k + m - 1) % m]];
    const Vector& b = v[remaining[k]];
    const Vector& c = v[remaining[(k + 1) % m]];
    return std::abs(cross(b - a, c - b)) <= 1e-12 * (b - a).norm() * (c - b).norm();
  };

  while (remaining.size() > 3) {
    const std::size_t m = remaining.size();
    // A collinear vertex adds no area; dropping it keeps the ears well shaped.
    bool removed = false;
    for (std::size_t k = 0; k < m && !removed; ++k)
      if (collinear(k)) {
        remaining.erase(remaining.begin() + long(k));
        removed = true;
      }
    if (removed) continue;

    std::size_t ear = m;
    double bestTurn = -std::numeric_limits<double>::infinity();
    std::size_t mostConvex = 0;
    for (std::size_t k = 0; k < m && ear == m; ++k) {
      const double t = turn(k);
      if (t > bestTurn) {
        bestTurn = t;
        mostConvex = k;
      }
      if (t <= 0.0) continue;  // reflex vertex: not an ear
      const Vector& a = v[remaining[(k + m - 1) % m]];
      const Vector& b = v[remaining[k]];
      const Vector& c = v[remaining[(k + 1) % m]];
      bool empty = true;
      for (std::size_t q = 0; q < m && empty; ++q) {
        if (q == k || q == (k + 1) % m || q == (k + m - 1) % m) continue;
        const Vector& p = v[remaining[q]];
        if (p == a || p == b || p == c) continue;
        if (pointInTriangleInclusive(p, a, b, c)) empty = false;
      }
      if (empty) ear = k;
    }
    // A simple polygon always has an ear; rounding can hide it, so fall back to the most
    // convex vertex rather than loop forever.
    if (ear == m) ear = mostConvex;
    triangles.push_back(
        {v[remaining[(ear + m - 1) % m]], v[remaining[ear]], v[remaining[(ear + 1) % m]]});
    remaining.erase(remaining.begin() + long(ear));
  }
  const std::array<Vector, 3> last{v[remaining[0]], v[remaining[1]], v[remaining[2]]};
  if (cross(last[1] - last[0], last[2] - last[1]) != 0.0) triangles.push_back(last);
  return triangles;
}

bool interiorsOverlap(const Polygon& first, const Polygon& second, double tolerance) {
  const BoundingBox box1 = boundingBox(first), box2 = boundingBox(second);
  if (box1.max.x() <= box2.min.x() + tolerance || box2.max.x() <= box1.min.x() + tolerance ||
      box1.max.y() <= box2.min.y() + tolerance || box2.max.y() <= box1.min.y() + tolerance)
    return false;
  // Two regions share area iff some triangle of one shares area with some triangle of
  // the other, and for two triangles (convex) the separating-axis test is exact.
  const auto triangles1 = triangulatePolygon(first);
  const auto triangles2 = triangulatePolygon(second);
  for (const auto& t1 : triangles1)
    for (const auto& t2 : triangles2)
      if (convexSetsOverlap(t1, t2, tolerance)) return true;
  return false;
}

bool segmentCrossesInterior(const Vector& a, const Vector& b, const Polygon& polygon,
                            double tolerance) {
  // Cut [a, b] where it meets the polygon's edges; between two cuts it is entirely
  // inside, outside or on the boundary, so testing the middle of each piece decides.
  // (A separating-axis test on the polygon's triangles would miss a segment that runs
  // along an internal diagonal of the triangulation.)
  const Vector ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  if (lengthSquared == 0.0) return locatePoint(a, polygon, tolerance) == PointLocation::inside;
  std::vector<double> cuts{0.0, 1.0};
  const std::size_t n = polygon.size();
  auto parameterOf = [&](const Vector& p) { return (p - a).dot(ab) / lengthSquared; };
  for (std::size_t i = 0; i < n; ++i) {
    const Vector& c = polygon[i];
    const Vector& d = polygon[(i + 1) % n];
    if (!segmentsIntersect(a, b, c, d)) continue;
    const Vector cd = d - c;
    const double denominator = cross(ab, cd);
    if (denominator != 0.0) {
      cuts.push_back(cross(c - a, cd) / denominator);
    } else {  // collinear overlap: the edge's ends bound the shared piece
      cuts.push_back(parameterOf(c));
      cuts.push_back(parameterOf(d));
    }
  }
  for (double& t : cuts) t = std::clamp(t, 0.0, 1.0);
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (cuts[k + 1] - cuts[k] <= 0.0) continue;
    const Vector middle = a + 0.5 * (cuts[k] + cuts[k + 1]) * ab;
    if (locatePoint(middle, polygon, tolerance) == PointLocation::inside) return true;
  }
  return false;
}

}  // namespace pfem
