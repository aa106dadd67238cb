#include "solve/ParticleMotion.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Polygon.hpp"

namespace pfem {

namespace {

// Parameter s in [0, 1] where p + s (q - p) crosses segment ab, or a negative number.
double crossing(const Vector& p, const Vector& q, const Vector& a, const Vector& b) {
  const Vector r = q - p, w = b - a;
  const double denominator = cross(r, w);
  if (denominator == 0) return -1;
  const double s = cross(a - p, w) / denominator;
  const double t = cross(a - p, r) / denominator;
  return (s >= 0 && s <= 1 && t >= 0 && t <= 1) ? s : -1;
}

}  // namespace

ParticleMotion::ParticleMotion(const CaseState& state, double clearance,
                               std::optional<DomainBox> domain)
    : clearance_(clearance) {
  buildWallIndex(state);
  domain_ = domain ? *domain : defaultDomain(state);
}

DomainBox ParticleMotion::defaultDomain(const CaseState& state) {
  Vector lo = Vector::Constant(1e300), hi = Vector::Constant(-1e300);
  const Nodes& n = state.nodes;
  const bool haveWalls = !state.wallSegments.empty();
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n.isWall(i) || !haveWalls) {
      lo = lo.cwiseMin(n.x[i]);
      hi = hi.cwiseMax(n.x[i]);
    }
  // A flat bed (or a single wall) has no height: each side grows by a quarter of the larger
  // of its own size and a quarter of the largest one, so that the layer on it is inside.
  const Vector size = hi - lo;
  const double largest = std::max(size.maxCoeff(), 1e-12);
  const Vector margin = 0.25 * size.cwiseMax(Vector::Constant(0.25 * largest));
  return {lo - margin, hi + margin};
}

void ParticleMotion::buildWallIndex(const CaseState& state) {
  walls_.clear();
  std::vector<Vector> midpoints;
  wallReach_ = 0;
  for (const Segment& s : state.wallSegments) {
    const Vector& a = state.nodes.x[s[0]];
    const Vector& b = state.nodes.x[s[1]];
    walls_.push_back({a, b});
    midpoints.push_back(0.5 * (a + b));
    wallReach_ = std::max(wallReach_, 0.5 * (b - a).norm());
  }
  wallGrid_.build(midpoints, std::max(2 * wallReach_, 1e-12));
}

bool ParticleMotion::keepOffWalls(Vector& x, const Vector& from, Vector& u, double h) const {
  if (walls_.empty()) return false;
  bool corrected = false;
  const double gap = clearance_ * h;
  // 1. A path through a wall stops at the first wall it meets, on the side it came from.
  const double travel = (x - from).norm();
  const Vector middle = 0.5 * (x + from);
  double first = 2.0;
  int hit = -1;
  wallGrid_.forEachNear(middle, 0.5 * travel + wallReach_, [&](int k) {
    const double s = crossing(from, x, walls_[k][0], walls_[k][1]);
    if (s >= 0 && s < first) first = s, hit = k;
  });
  if (hit >= 0) {
    const Vector& a = walls_[hit][0];
    const Vector& b = walls_[hit][1];
    Vector normal(-(b - a).y(), (b - a).x());
    normal.normalize();
    if (normal.dot(from - a) < 0) normal = -normal;  // towards the side it came from
    x = from + first * (x - from) + gap * normal;
    const double into = u.dot(normal);
    if (into < 0) u -= into * normal;
    corrected = true;
  }
  // 2. Keep the clearance (twice: a push off one wall may approach another in a corner).
  for (int pass = 0; pass < 2 && gap > 0; ++pass) {
    bool pushed = false;
    wallGrid_.forEachNear(x, gap + wallReach_, [&](int k) {
      const Vector c = closestPointOnSegment(x, walls_[k][0], walls_[k][1]);
      const Vector away = x - c;
      const double distance = away.norm();
      if (distance >= gap) return;
      Vector normal;
      if (distance > 1e-14 * h) {
        normal = away / distance;
      } else {  // on the wall: go back towards where it came from
        const Vector w = walls_[k][1] - walls_[k][0];
        normal = Vector(-w.y(), w.x()).normalized();
        if (normal.dot(from - c) < 0) normal = -normal;
      }
      x = c + gap * normal;
      const double into = u.dot(normal);
      if (into < 0) u -= into * normal;
      pushed = true;
    });
    if (!pushed) break;
    corrected = true;
  }
  return corrected;
}

MotionReport ParticleMotion::move(CaseState& state, double dt) {
  MotionReport report;
  Nodes& n = state.nodes;
  std::vector<bool> keep(n.size(), true);
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n.isWall(i)) continue;
    const Vector from = n.x[i];
    n.x[i] += dt * n.u[i];
    if (keepOffWalls(n.x[i], from, n.u[i], n.h[i])) ++report.wallCorrections;
    if (!domain_.contains(n.x[i])) {
      keep[i] = false;
      ++report.removed;
      if (report.removedVolume.empty()) report.removedVolume.assign(n.materialNames.size(), 0.0);
      if (n.material[i] >= 0 && std::size_t(n.material[i]) < report.removedVolume.size())
        report.removedVolume[n.material[i]] += n.h[i] * n.h[i];
    }
  }
  if (report.removed > 0) removeNodes(state, keep);
  return report;
}

}  // namespace pfem
