#include "post/ImpactForce.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pfem {

namespace {

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// D = sym(grad u) of a P1 velocity on the (counter-clockwise) triangle t.
Tensor strainRateOf(const Nodes& nodes, const Triangle& t) {
  const Vector &xa = nodes.x[t[0]], &xb = nodes.x[t[1]], &xc = nodes.x[t[2]];
  const double twiceArea = (xb - xa).x() * (xc - xa).y() - (xb - xa).y() * (xc - xa).x();
  Tensor gradient = Tensor::Zero();  // grad u, (i, j) = d u_i / d x_j
  for (int m = 0; m < 3; ++m) {
    const Vector& p = nodes.x[t[(m + 1) % 3]];
    const Vector& q = nodes.x[t[(m + 2) % 3]];
    const Vector shapeGradient(p.y() - q.y(), q.x() - p.x());  // times 1 / twiceArea
    gradient += nodes.u[t[m]] * shapeGradient.transpose() / twiceArea;
  }
  return 0.5 * (gradient + gradient.transpose());
}

}  // namespace

WallForce forceOnWall(const CaseState& state, const std::vector<double>& elementViscosity,
                      const std::function<bool(std::size_t segment)>& selected) {
  const Nodes& nodes = state.nodes;
  if (elementViscosity.size() != state.triangles.size())
    throw std::logic_error("forceOnWall: " + std::to_string(elementViscosity.size()) +
                           " viscosities for " + std::to_string(state.triangles.size()) +
                           " triangles");
  std::unordered_map<std::uint64_t, std::size_t> wanted;
  for (std::size_t s = 0; s < state.wallSegments.size(); ++s)
    if (selected(s)) wanted.emplace(edgeKey(state.wallSegments[s][0], state.wallSegments[s][1]), s);

  WallForce result;
  Vector normalSum = Vector::Zero();
  for (std::size_t e = 0; e < state.triangles.size(); ++e) {
    const Triangle& t = state.triangles[e];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (!nodes.isWall(a) || !nodes.isWall(b)) continue;
      if (!wanted.count(edgeKey(a, b))) continue;
      // Counter-clockwise triangle: the outward normal of edge a -> b is its right side.
      const Vector edge = nodes.x[b] - nodes.x[a];
      const double length = edge.norm();
      if (!(length > 0)) continue;
      const Vector normal(edge.y() / length, -edge.x() / length);
      // tau = 2 eta D(u) of the triangle.
      const Tensor tau = 2.0 * elementViscosity[e] * strainRateOf(nodes, t);
      const Vector pressureForce = 0.5 * (nodes.p[a] + nodes.p[b]) * length * normal;
      const Vector viscousForce = -length * (tau * normal);
      result.pressure += pressureForce;
      result.viscous += viscousForce;
      result.wettedLength += length;
      normalSum += length * normal;
    }
  }
  result.total = result.pressure + result.viscous;
  if (normalSum.norm() > 0) result.normal = normalSum.normalized();
  return result;
}

int segmentPatch(const Nodes& nodes, const Segment& segment) {
  return std::max(nodes.patch[segment[0]], nodes.patch[segment[1]]);
}

std::vector<double> elementViscosities(const CaseState& state,
                                       const TransportProperties& transport) {
  const Nodes& nodes = state.nodes;
  std::vector<double> eta(state.triangles.size(), 0.0);
  std::vector<double> history, updated;
  for (std::size_t e = 0; e < state.triangles.size(); ++e) {
    const Triangle& t = state.triangles[e];
    double pressure = 0;
    int particles = 0;
    for (int v : t)
      if (!nodes.isWall(v)) pressure += nodes.p[v], ++particles;
    if (particles == 0) continue;
    pressure /= particles;
    const Tensor strainRate = strainRateOf(nodes, t);
    for (int v : t) {
      if (nodes.isWall(v)) continue;
      const ConstitutiveLaw& law = *transport.materials.at(std::size_t(nodes.material[v])).law;
      history.assign(std::size_t(law.historySize()), 0.0);
      updated.assign(history.size(), 0.0);
      eta[e] += law.viscosity(strainRate, pressure, 0.0, history, updated) / particles;
    }
  }
  return eta;
}

namespace {

std::string vectorText(const Vector& v) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.6g %.6g)", v.x(), v.y());
  return text;
}

}  // namespace

ImpactForce::ImpactForce(const std::string& name, const Dictionary& dict,
                         const FunctionContext& context)
    : name_(name),
      context_(context),
      transport_(TransportProperties::read(
          Dictionary::fromFile(context.caseDir / "constant" / "transportProperties"))) {
  dict.checkKeys({"type", "patches", "segments", "box", "width", "normal"});
  patchNames_ = dict.get<std::vector<std::string>>("patches");
  if (patchNames_.empty()) dict.error("patches", "expected at least one patch, as patches (wall);");
  for (const std::string& patch : patchNames_) {
    const auto found = std::find(context.patchNames.begin(), context.patchNames.end(), patch);
    if (found == context.patchNames.end()) {
      const std::string near = nearestKey(patch, context.patchNames);
      dict.error("patches", "no patch '" + patch + "'" +
                                (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                "; the case's patches are: " + joined(context.patchNames, " "));
    }
    patches_.push_back(int(found - context.patchNames.begin()));
  }
  if (dict.found("segments")) {
    const std::vector<double> range = dict.get<std::vector<double>>("segments");
    if (range.size() != 2 || range[0] < 0 || range[1] < range[0] ||
        range[0] != std::floor(range[0]) || range[1] != std::floor(range[1]))
      dict.error("segments",
                 "expected (first last), two segment numbers from 0 with first <= last");
    segments_ = std::make_pair(int(range[0]), int(range[1]));
  }
  if (const Dictionary* box = dict.findDict("box")) {
    box->checkKeys({"min", "max"});
    const Vector low = box->get<Vector>("min"), high = box->get<Vector>("max");
    if (!(high.array() > low.array()).all())
      box->error("max", "expected max above min in every direction");
    box_ = std::make_pair(low, high);
  }
  if (dict.found("width")) {
    width_ = dict.get<double>("width");
    if (!(*width_ > 0) || !std::isfinite(*width_))
      dict.error("width", "expected a positive out-of-plane width [m]");
  }
  if (dict.found("normal")) {
    const Vector n = dict.get<Vector>("normal");
    if (!(n.norm() > 0)) dict.error("normal", "expected a non-zero vector");
    normal_ = n.normalized();
  }
}

bool ImpactForce::selected(const CaseState& state, std::size_t segment) const {
  const Segment& s = state.wallSegments[segment];
  const int patch = segmentPatch(state.nodes, s);
  if (std::find(patches_.begin(), patches_.end(), patch) == patches_.end()) return false;
  if (segments_) {
    // Its number along its patch's polyline: the segments of a wall come in order.
    int number = 0;
    for (std::size_t k = 0; k < segment; ++k)
      number += segmentPatch(state.nodes, state.wallSegments[k]) == patch;
    if (number < segments_->first || number > segments_->second) return false;
  }
  if (box_) {
    const Vector middle = 0.5 * (state.nodes.x[s[0]] + state.nodes.x[s[1]]);
    if ((middle.array() < box_->first.array()).any() ||
        (middle.array() > box_->second.array()).any())
      return false;
  }
  return true;
}

void ImpactForce::open(const CaseState& state, const WallForce& first) {
  // The normal of Fn: given, else the wetted segments' normal out of the fluid, else the
  // selected segments' left normal along their polylines (a dry wall at the start).
  Vector normal = normal_ ? *normal_ : first.normal;
  if (normal == Vector::Zero()) {
    for (std::size_t k = 0; k < state.wallSegments.size(); ++k)
      if (selected(state, k)) {
        const Vector edge =
            state.nodes.x[state.wallSegments[k][1]] - state.nodes.x[state.wallSegments[k][0]];
        normal += Vector(-edge.y(), edge.x());
      }
    if (normal.norm() > 0) normal.normalize();
  }
  normal_ = normal;
  std::vector<std::string> columns{"time", "Fx", "Fy", "Fn", "Ft"};
  if (width_) columns.insert(columns.end(), {"FxWidth", "FyWidth"});
  std::vector<std::string> comments{"Force of the flow on the walls (" + joined(patchNames_, " ") +
                                    ") [N/m of width]: " + "Fn along the normal " +
                                    vectorText(normal) + ", Ft along " +
                                    vectorText(Vector(normal.y(), -normal.x()))};
  if (width_) {
    char text[96];
    std::snprintf(text, sizeof text, "FxWidth, FyWidth: the same over the width %g m [N]", *width_);
    comments.emplace_back(text);
  }
  file_ = std::make_unique<DataFile>(
      postProcessingFile(context_.caseDir, name_, context_.startTimeName, "force.dat"), columns,
      comments);
}

void ImpactForce::execute(const CaseState& state) {
  const WallForce force = forceOnWall(state, elementViscosities(state, transport_),
                                      [&](std::size_t k) { return selected(state, k); });
  if (!file_) open(state, force);
  const Vector n = *normal_, t(n.y(), -n.x());
  last_ = force.total;
  lastTime_ = state.time;
  if (last_.norm() > largest_) largest_ = last_.norm(), timeOfLargest_ = state.time;
  std::vector<double> row{state.time, last_.x(), last_.y(), last_.dot(n), last_.dot(t)};
  if (width_) row.insert(row.end(), {*width_ * last_.x(), *width_ * last_.y()});
  file_->append(row);
}

void ImpactForce::flush() const {
  if (file_) file_->flush();
}

std::string ImpactForce::progress() const {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "F %.4g", last_.norm());
  return buffer;
}

std::string ImpactForce::summary() const {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer,
                "%s: largest |F| %.6g N/m at t = %.6g s; at t = %.6g s F = (%.6g %.6g) N/m",
                name_.c_str(), largest_, timeOfLargest_, lastTime_, last_.x(), last_.y());
  return buffer;
}

}  // namespace pfem
