// setBoundaryFlags lives apart from the CGAL translation unit so that it (and whoever
// edits it) compiles in a second, not twelve.
#include <algorithm>
#include <cmath>

#include "core/DisjointSets.hpp"
#include "mesh/AlphaShapeMesher.hpp"

namespace pfem {

namespace {
// A piece of the mesh (triangles joined by shared nodes, wall nodes included) with no
// free-surface particle has no p = 0 anywhere, and when its outline is all wall nodes held
// by their conditions, a constant pressure over it is in the null space of the step system:
// the factorization fails at every dt ("KLU: singular matrix"). It happens to a particle
// left alone in a corner, in a fan of wall-wall-particle triangles whose outer edges join
// wall nodes across the corner (damBreak at a/32, t = 0.961 s: every halved step failed).
// Such a piece is walled in only by the mesh (its outer edges face air), so its first
// particle is given the free-surface flag, the pressure reference p = 0; a fluid body that
// is really closed (a full box) then has its pressure relative to that particle.
void givePressureReferenceToWalledInPieces(Nodes& nodes, const std::vector<Triangle>& triangles) {
  DisjointSets pieces(nodes.size());
  for (const Triangle& t : triangles) {
    pieces.join(t[1], t[0]);
    pieces.join(t[2], t[0]);
  }
  // Per piece: whether it has a free-surface particle, and its first particle.
  std::vector<char> referenced(nodes.size(), 0);
  std::vector<int> first(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes.isWall(i) || (nodes.flags[i] & NodeFlag::isolated)) continue;
    const int r = pieces.root(int(i));
    if (nodes.flags[i] & NodeFlag::freeSurface) referenced[r] = 1;
    if (first[r] < 0) first[r] = int(i);
  }
  for (std::size_t r = 0; r < nodes.size(); ++r)
    if (first[r] >= 0 && !referenced[r]) nodes.flags[first[r]] |= NodeFlag::freeSurface;
}
}  // namespace

void setBoundaryFlags(Nodes& nodes, const std::vector<Triangle>& triangles) {
  const std::size_t n = nodes.size();
  constexpr std::uint8_t meshFlags =
      NodeFlag::freeSurface | NodeFlag::isolated | NodeFlag::interface;

  std::vector<int> start, incident;
  triangleIncidence(n, triangles, start, incident);

  // The triangles are counter-clockwise, so an edge shared by two triangles runs i -> j
  // in one and j -> i in the other. Around node i, each triangle (i, next, previous)
  // holds the edges i -> next and previous -> i; the edge to `next` is shared iff `next`
  // is the `previous` of another triangle of i. No sorting, no per-node containers.
  std::vector<int> nexts, previouses;
  nexts.reserve(32);
  previouses.reserve(32);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t flags = std::uint8_t(nodes.flags[i] & ~meshFlags);
    if (nodes.isWall(i)) {
      nodes.flags[i] = flags;
      continue;
    }
    if (start[i] == start[i + 1]) {
      nodes.flags[i] = std::uint8_t(flags | NodeFlag::isolated);
      continue;
    }
    nexts.clear();
    previouses.clear();
    bool otherMaterial = false;
    for (int k = start[i]; k < start[i + 1]; ++k) {
      const Triangle& t = triangles[incident[k]];
      const int r = t[0] == int(i) ? 0 : (t[1] == int(i) ? 1 : 2);
      const int next = t[(r + 1) % 3], previous = t[(r + 2) % 3];
      nexts.push_back(next);
      previouses.push_back(previous);
      for (int v : {next, previous})
        if (!nodes.isWall(v) && nodes.material[v] != nodes.material[i]) otherMaterial = true;
    }
    bool onBoundary = false;
    for (int next : nexts)
      if (std::find(previouses.begin(), previouses.end(), next) == previouses.end()) {
        onBoundary = true;
        break;
      }
    if (onBoundary) flags |= NodeFlag::freeSurface;
    if (otherMaterial) flags |= NodeFlag::interface;
    nodes.flags[i] = flags;
  }
  givePressureReferenceToWalledInPieces(nodes, triangles);
}

}  // namespace pfem

namespace pfem {

namespace {

// Keeps the triangles whose drop[e] is false, in order, and sets the flags again.
void removeTriangles(Nodes& nodes, std::vector<Triangle>& triangles,
                     const std::vector<bool>& drop) {
  std::size_t kept = 0;
  for (std::size_t e = 0; e < triangles.size(); ++e)
    if (!drop[e]) triangles[kept++] = triangles[e];
  triangles.resize(kept);
  setBoundaryFlags(nodes, triangles);
}

}  // namespace

std::size_t dropWallCornerTriangles(Nodes& nodes, std::vector<Triangle>& triangles,
                                    const Vector& up) {
  // The slope below which an edge counts as level: 0.05 rad, about 3 degrees.
  constexpr double levelTolerance = 0.05;
  // To ask whether a particle shares a wall node with another of its triangles.
  std::vector<int> start, incident;
  triangleIncidence(nodes.size(), triangles, start, incident);
  auto sharedElsewhere = [&](int particle, int wallNode, std::size_t self) {
    for (int k = start[particle]; k < start[particle + 1]; ++k) {
      if (std::size_t(incident[k]) == self) continue;
      const Triangle& t = triangles[incident[k]];
      if (t[0] == wallNode || t[1] == wallNode || t[2] == wallNode) return true;
    }
    return false;
  };
  std::vector<bool> drop(triangles.size(), false);
  std::size_t dropped = 0;
  for (std::size_t e = 0; e < triangles.size(); ++e) {
    const Triangle& t = triangles[e];
    int walls[2], count = 0, particle = -1;
    for (int v : t) {
      if (nodes.isWall(v)) {
        if (count < 2) walls[count] = v;
        ++count;
      } else {
        particle = v;
      }
    }
    if (count != 2 || !(nodes.flags[particle] & NodeFlag::freeSurface)) continue;
    const bool shared0 = sharedElsewhere(particle, walls[0], e);
    const bool shared1 = sharedElsewhere(particle, walls[1], e);
    if (shared0 && shared1) continue;  // the particle is held by both: fluid on both sides
    if (!shared0 && !shared1) {
      // The particle touches the wall only through this triangle: a free-surface particle
      // grazing the wall (a front's tip, a drop landing); the triangle is the air beside it.
      drop[e] = true, ++dropped;
      continue;
    }
    const int inner = shared0 ? walls[0] : walls[1];
    const int outer = shared0 ? walls[1] : walls[0];
    // A free edge level with the particle (across gravity) is a free surface at rest ending
    // on the wall at its own level, whatever the wall's slope: the fluid's own corner.
    const Vector freeEdge = nodes.x[outer] - nodes.x[particle];
    if (std::abs(up.dot(freeEdge)) <= levelTolerance * freeEdge.norm() && up != Vector::Zero())
      continue;
    // The particle level with the inner node along the wall: the triangle reaches past the free
    // surface along the wall. Level with the outer node: it is the fluid's own corner; keep it.
    const Vector along = nodes.x[outer] - nodes.x[inner];
    const double t01 = (nodes.x[particle] - nodes.x[inner]).dot(along) / along.squaredNorm();
    if (t01 < 0.5) drop[e] = true, ++dropped;
  }
  if (dropped == 0) return 0;
  removeTriangles(nodes, triangles, drop);
  return dropped;
}

}  // namespace pfem

namespace pfem {

std::size_t dropAirAboveStillSurface(Nodes& nodes, std::vector<Triangle>& triangles,
                                     const Vector& up) {
  if (up == Vector::Zero()) return 0;
  constexpr double levelTolerance = 0.05;  // of h: what counts as one level
  std::size_t dropped = 0;
  // Each pass uncovers the next layer of an air wedge under an overhanging wall: a particle
  // becomes free surface once the triangle above it is gone.
  for (std::size_t pass = 0; pass < triangles.size(); ++pass) {
    std::vector<bool> drop(triangles.size(), false);
    std::size_t droppedNow = 0;
    for (std::size_t e = 0; e < triangles.size(); ++e) {
      const Triangle& t = triangles[e];
      const double tolerance = levelTolerance * (nodes.h[t[0]] + nodes.h[t[1]] + nodes.h[t[2]]) / 3;
      for (int k = 0; k < 3 && !drop[e]; ++k) {
        // The edge (a, b) level at the surface, the wall node c above it.
        const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        if (!nodes.isWall(c)) continue;
        const bool surface = (!nodes.isWall(a) && (nodes.flags[a] & NodeFlag::freeSurface)) ||
                             (!nodes.isWall(b) && (nodes.flags[b] & NodeFlag::freeSurface));
        if (!surface) continue;
        const double ha = up.dot(nodes.x[a]), hb = up.dot(nodes.x[b]);
        if (std::abs(ha - hb) > tolerance || up.dot(nodes.x[c]) <= std::max(ha, hb) + tolerance)
          continue;
        drop[e] = true, ++droppedNow;
      }
    }
    if (droppedNow == 0) break;
    removeTriangles(nodes, triangles, drop);
    dropped += droppedNow;
  }
  return dropped;
}

}  // namespace pfem
