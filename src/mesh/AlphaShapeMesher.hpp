#pragma once
// The PFEM mesh (doc/theory.md, "Mesh: the alpha shape"): CGAL Delaunay triangulation of all nodes
// (particles and wall nodes), filtered by the alpha-shape test. The only CGAL user; no
// CGAL type appears in this header.
#include <memory>
#include <vector>

#include "core/CaseState.hpp"

namespace pfem {

struct MeshingStatistics {
  std::size_t delaunayTriangles = 0;
  std::size_t keptTriangles = 0;
  std::size_t freeSurfaceNodes = 0;
  std::size_t isolatedParticles = 0;
};

class AlphaShapeMesher {
 public:
  // alpha: a triangle is kept when its circumradius < alpha * h, h the mean spacing of
  // its three nodes (alpha ~ 1.2-1.4). up: the direction against gravity (unit, or
  // zero without gravity), for the free surface at walls (dropWallCornerTriangles).
  explicit AlphaShapeMesher(double alpha, const Vector& up = Vector::Zero());
  ~AlphaShapeMesher();
  AlphaShapeMesher(const AlphaShapeMesher&) = delete;
  AlphaShapeMesher& operator=(const AlphaShapeMesher&) = delete;

  // Triangulates nodes.x; keeps the triangles that pass the alpha test and are not made
  // of wall nodes only; orients them counter-clockwise; drops the air above a still
  // surface under a wall (dropAirAboveStillSurface) and wall-corner triangles
  // (dropWallCornerTriangles). Then sets the freeSurface,
  // isolated and interface flags of the particles (see setBoundaryFlags).
  MeshingStatistics mesh(Nodes& nodes, std::vector<Triangle>& triangles);

  // The same for the nodes after nodes appended since the last mesh() (the others neither
  // moved nor renumbered since): they are inserted into the kept Delaunay triangulation,
  // which is then the triangulation of all nodes, instead of triangulating all again.
  MeshingStatistics addNodes(Nodes& nodes, std::size_t firstNew, std::vector<Triangle>& triangles);

  double alpha() const { return alpha_; }

 private:
  MeshingStatistics extract(Nodes& nodes, std::vector<Triangle>& triangles);
  double alpha_;
  Vector up_;
  struct Triangulation;
  std::unique_ptr<Triangulation> delaunay_;
};

// Flags from a given mesh, without CGAL: a particle is freeSurface if it lies on an edge
// used by exactly one triangle, isolated if it is in no triangle, interface if it shares
// a triangle with a particle of another material. Wall nodes keep only the wall flag. A
// piece of the mesh with no free-surface particle (a particle walled in by wall-wall-particle
// triangles in a corner) gets one, its first particle: the pressure's reference.
void setBoundaryFlags(Nodes& nodes, const std::vector<Triangle>& triangles);

// Drops the triangles made of two wall nodes and one free-surface particle that reach
// past the free surface along the wall: the particle shares neither wall node with another
// triangle (it grazes the wall, like a front's tip), or it shares one (the inner one) and
// lies level with it, not with the other (outer) one. Such a triangle is air between a wall and a
// free surface that meets it (above the waterline in a corner, beyond the toe of a column on the
// bed): its free edge would carry a non-zero pressure (the pressure is linear in it, p = 0 at the
// particle only), a spurious traction that sets water at rest in motion. Where the particle is
// level with the outer node the triangle is the fluid's own corner and stays.
//
// "Level" above is measured along the wall, which is right for a vertical wall only. Where
// gravity is known (`up` = -g/|g|, zero when there is none), a triangle whose free edge (from
// the particle to the outer node) is level across gravity to within 0.05 rad also stays: a
// still free surface that ends on a sloping bank at its own level, where along the bank the
// particle may be nearer the node below (an acute waterline on a gentle slope).
// Sets the flags again; returns how many were dropped.
std::size_t dropWallCornerTriangles(Nodes& nodes, std::vector<Triangle>& triangles,
                                    const Vector& up = Vector::Zero());

// With gravity (`up` = -g/|g|; nothing happens when it is zero), drops the triangles that
// are air above a still free surface: those with an edge at one level (its two ends within
// 0.05 h across gravity, one of them a free-surface particle) and a wall node as the third
// node, above that level. Under a wall that leans over the water the alpha shape bridges the
// wedge of air between the surface and the wall (a wall node up to 2 alpha h away joins
// surface particles, or a surface particle and the waterline's wall node); its free edges
// rise to the wall and would carry the negative pressure of the wall node, as in
// dropWallCornerTriangles. Repeats until no triangle goes (each pass bares the particles under
// the last one). Sets the flags again; returns how many were dropped.
std::size_t dropAirAboveStillSurface(Nodes& nodes, std::vector<Triangle>& triangles,
                                     const Vector& up);

// An order of the points along a space-filling curve (CGAL's spatial sort), used to
// number unknowns so that neighbours are close in memory and in the matrix.
std::vector<int> spatialOrder(const std::vector<Vector>& points);

}  // namespace pfem
