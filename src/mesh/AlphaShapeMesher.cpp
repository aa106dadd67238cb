// The only translation unit that sees CGAL (doc/theory.md, "Cost of a step"): it is slow to
// compile, so nothing else in the project includes a CGAL header.
#include "mesh/AlphaShapeMesher.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/hilbert_sort.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace pfem {

namespace {

// Exact predicates are all Delaunay needs; the circumradius test below uses our own
// double coordinates.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;  // node index
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;

// Readable property map: node index -> CGAL point, for sorting indices by position.
struct IndexToPoint {
  using key_type = int;
  using value_type = Point;
  using reference = Point;
  using category = boost::readable_property_map_tag;
  const std::vector<Vector>* points;
  friend Point get(const IndexToPoint& map, int i) {
    const Vector& p = (*map.points)[std::size_t(i)];
    return Point(p.x(), p.y());
  }
};

}  // namespace

struct AlphaShapeMesher::Triangulation {
  Delaunay delaunay;
  std::size_t nodeCount = 0;  // the nodes it holds: 0 .. nodeCount-1
};

AlphaShapeMesher::AlphaShapeMesher(double alpha, const Vector& up)
    : alpha_(alpha), up_(up), delaunay_(std::make_unique<Triangulation>()) {}
AlphaShapeMesher::~AlphaShapeMesher() = default;

MeshingStatistics AlphaShapeMesher::mesh(Nodes& nodes, std::vector<Triangle>& triangles) {
  const std::size_t n = nodes.size();
  std::vector<std::pair<Point, int>> input;
  input.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    input.emplace_back(Point(nodes.x[i].x(), nodes.x[i].y()), int(i));

  // Range insertion sorts the points along a space-filling curve first (doc/theory.md,
  // "Cost of a step"), which makes each point location walk short. Of two identical points only
  // one is inserted; the other ends in no triangle and is flagged isolated.
  delaunay_->delaunay.clear();
  delaunay_->delaunay.insert(input.begin(), input.end());
  delaunay_->nodeCount = n;
  return extract(nodes, triangles);
}

MeshingStatistics AlphaShapeMesher::addNodes(Nodes& nodes, std::size_t firstNew,
                                             std::vector<Triangle>& triangles) {
  if (firstNew != delaunay_->nodeCount || firstNew > nodes.size())
    throw std::logic_error("AlphaShapeMesher::addNodes: the nodes before " +
                           std::to_string(firstNew) + " are not those of the last mesh (" +
                           std::to_string(delaunay_->nodeCount) + " nodes)");
  Delaunay& delaunay = delaunay_->delaunay;
  Delaunay::Face_handle hint;
  for (std::size_t i = firstNew; i < nodes.size(); ++i) {
    // An added node lies between mesh nodes: start the point location at the last one.
    const std::size_t before = delaunay.number_of_vertices();
    const auto vertex = delaunay.insert(Point(nodes.x[i].x(), nodes.x[i].y()), hint);
    if (delaunay.number_of_vertices() > before) vertex->info() = int(i);  // else a duplicate
    hint = vertex->face();
  }
  delaunay_->nodeCount = nodes.size();
  return extract(nodes, triangles);
}

MeshingStatistics AlphaShapeMesher::extract(Nodes& nodes, std::vector<Triangle>& triangles) {
  const std::size_t n = nodes.size();
  Delaunay& delaunay = delaunay_->delaunay;

  // A square of three wall nodes and a particle (a lattice in a tank's corner) is
  // cocircular, and the Delaunay triangulation may split it either way. Split along the
  // wall-only diagonal, the wall-only half is dropped and the corner of the fluid goes
  // missing, or comes back at the next remesh: a volume jump of h^2/2 at rest. Flipping
  // such ties so that both halves hold the particle keeps the triangulation Delaunay
  // (the four points are on one circle, to round-off) and the mesh the same.
  for (bool flipped = true; flipped;) {
    flipped = false;
    for (auto face = delaunay.finite_faces_begin(); face != delaunay.finite_faces_end(); ++face) {
      if (!(nodes.isWall(face->vertex(0)->info()) && nodes.isWall(face->vertex(1)->info()) &&
            nodes.isWall(face->vertex(2)->info())))
        continue;
      for (int i = 0; i < 3; ++i) {
        const auto neighbour = face->neighbor(i);
        if (delaunay.is_infinite(neighbour)) continue;
        const auto opposite = neighbour->vertex(neighbour->index(face));
        if (nodes.isWall(opposite->info())) continue;
        // On the circle up to round-off (particles at rest still move by 1e-17 m).
        const Point centre = CGAL::circumcenter(face->vertex(0)->point(), face->vertex(1)->point(),
                                                face->vertex(2)->point());
        const double radius = std::sqrt(CGAL::squared_distance(centre, face->vertex(0)->point()));
        // Only a tie the alpha shape would keep: wall nodes along a sloping or curved wall
        // are collinear only to round-off, and the flat wall-only triangles between them
        // have huge circles that every nearby particle is "on" to a relative 1e-9.
        const double spacing =
            (nodes.h[face->vertex(0)->info()] + nodes.h[face->vertex(1)->info()] +
             nodes.h[face->vertex(2)->info()]) /
            3.0;
        if (!(radius < alpha_ * spacing)) continue;
        const double distance = std::sqrt(CGAL::squared_distance(centre, opposite->point()));
        if (std::abs(distance - radius) > 1e-9 * radius) continue;
        delaunay.flip(face, i);
        flipped = true;
        break;
      }
      if (flipped) break;
    }
  }

  MeshingStatistics statistics;
  statistics.delaunayTriangles = delaunay.number_of_faces();
  triangles.clear();
  triangles.reserve(statistics.delaunayTriangles);

  // The alpha shape, with one alpha per triangle: h differs from node to node (each body
  // and wall has its own spacing), so CGAL's Alpha_shape_2 with a single alpha does not
  // fit; the circumradius test on the Delaunay faces is the same classification
  // (doc/theory.md, "Mesh: the alpha shape").
  const double alphaSquared = alpha_ * alpha_;
  for (auto face = delaunay.finite_faces_begin(); face != delaunay.finite_faces_end(); ++face) {
    const int i0 = face->vertex(0)->info();
    const int i1 = face->vertex(1)->info();
    const int i2 = face->vertex(2)->info();
    // A triangle of wall nodes only would glue the walls together.
    if (nodes.isWall(i0) && nodes.isWall(i1) && nodes.isWall(i2)) continue;
    const Vector& a = nodes.x[i0];
    const Vector& b = nodes.x[i1];
    const Vector& c = nodes.x[i2];
    const Vector ab = b - a, bc = c - b, ca = a - c;
    const double twiceArea = ab.x() * (-ca.y()) - ab.y() * (-ca.x());  // cross(ab, ac)
    // R = |ab| |bc| |ca| / (4 A) = |ab| |bc| |ca| / (2 twiceArea), so
    // R < alpha h  <=>  |ab|^2 |bc|^2 |ca|^2 < 4 (alpha h)^2 twiceArea^2,
    // which needs no square root or division and rejects flat triangles.
    const double meanSpacing = (nodes.h[i0] + nodes.h[i1] + nodes.h[i2]) / 3.0;
    const double productOfSquares = ab.squaredNorm() * bc.squaredNorm() * ca.squaredNorm();
    if (!(productOfSquares <
          4.0 * alphaSquared * meanSpacing * meanSpacing * twiceArea * twiceArea))
      continue;
    // CGAL's faces are counter-clockwise; the check costs nothing and guards the promise.
    if (twiceArea > 0.0)
      triangles.push_back({i0, i1, i2});
    else
      triangles.push_back({i0, i2, i1});
  }
  statistics.keptTriangles = triangles.size();

  setBoundaryFlags(nodes, triangles);
  dropAirAboveStillSurface(nodes, triangles, up_);
  dropWallCornerTriangles(nodes, triangles, up_);
  statistics.keptTriangles = triangles.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (nodes.flags[i] & NodeFlag::freeSurface) ++statistics.freeSurfaceNodes;
    if (nodes.flags[i] & NodeFlag::isolated) ++statistics.isolatedParticles;
  }
  return statistics;
}

std::vector<int> spatialOrder(const std::vector<Vector>& points) {
  std::vector<int> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  // Sort the indices, reading each one's point through a property map: the points
  // themselves are neither copied nor moved. CGAL::hilbert_sort, not spatial_sort:
  // spatial_sort runs the Hilbert sort on random rounds of growing size (which makes
  // incremental Delaunay insertion robust) and so jumps between rounds; for numbering
  // unknowns one Hilbert curve is better (on a shuffled 100 x 100 lattice consecutive
  // points are 1.2 h apart on average, against 2.1 h with spatial_sort).
  using SortTraits = CGAL::Spatial_sort_traits_adapter_2<Kernel, IndexToPoint>;
  CGAL::hilbert_sort(order.begin(), order.end(), SortTraits(IndexToPoint{&points}),
                     CGAL::Hilbert_sort_median_policy());
  return order;
}

}  // namespace pfem
