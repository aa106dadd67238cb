#pragma once
// Plane geometry on points, segments and simple polygons: what blockPfemMesh needs to
// check a scene (bodies that overlap, walls that cut through a body, polygons that cross
// themselves) and to fill bodies with particles. A polygon is its list of vertices,
// implicitly closed (the last vertex connects back to the first); edge i runs from
// vertex i to vertex i + 1.
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "core/Vector.hpp"

namespace pfem {

using Polygon = std::vector<Vector>;

struct BoundingBox {
  Vector min = Vector::Zero(), max = Vector::Zero();
};

// z component of the 3D cross product of (a, 0) and (b, 0).
inline double cross(const Vector& a, const Vector& b) { return a.x() * b.y() - a.y() * b.x(); }

// Shoelace formula: > 0 when the vertices run counter-clockwise.
double signedArea(const Polygon& polygon);
double polygonArea(const Polygon& polygon);

BoundingBox boundingBox(const std::vector<Vector>& points);

// The point of the closed segment [a, b] nearest to p (a when a == b).
Vector closestPointOnSegment(const Vector& p, const Vector& a, const Vector& b);

// Euclidean distance from p to the closed segment [a, b] (a == b allowed).
double distancePointSegment(const Vector& p, const Vector& a, const Vector& b);

// True if the closed segments [a, b] and [c, d] share at least one point: crossing,
// touching at an end, or overlapping along a common line.
bool segmentsIntersect(const Vector& a, const Vector& b, const Vector& c, const Vector& d);

enum class PointLocation { outside, boundary, inside };

// Where p lies with respect to a simple polygon; p counts as on the boundary when it is
// within `tolerance` of an edge. Crossing-number test otherwise (either orientation).
PointLocation locatePoint(const Vector& p, const Polygon& polygon, double tolerance);

// The first pair of edges (i < j) of the polygon that meet although they are not
// neighbours, or neighbours that fold back onto each other; nullopt for a simple polygon.
// Zero-length edges (repeated vertices) are reported as the pair (i, i).
std::optional<std::pair<int, int>> findSelfIntersection(const Polygon& polygon);

// Ear-clipping triangulation of a simple polygon (either orientation); the triangles are
// counter-clockwise and cover the polygon exactly. Collinear vertices are skipped.
std::vector<std::array<Vector, 3>> triangulatePolygon(const Polygon& polygon);

// True if the interiors of two simple polygons share a region: they penetrate by more
// than `tolerance`. Polygons that only touch along edges or at points do not overlap.
// Exact for convex pieces (separating-axis test on the triangles of both polygons).
bool interiorsOverlap(const Polygon& first, const Polygon& second, double tolerance);

// True if the segment [a, b] passes through the interior of the polygon by more than
// `tolerance`; a segment lying along the polygon's boundary or touching it does not.
bool segmentCrossesInterior(const Vector& a, const Vector& b, const Polygon& polygon,
                            double tolerance);

}  // namespace pfem
