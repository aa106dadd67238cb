#include "post/ImpactForce.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unordered_map>

#include "fem/P1Element.hpp"
#include "geometry/Scene.hpp"
#include "io/CaseFiles.hpp"
#include "materials/ElementMaterial.hpp"

namespace pfem {

namespace {

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// D = sym(grad u) of the P1 velocity on triangle t (zero on a degenerate one).
Tensor strainRateOf(const Nodes& nodes, const Triangle& t) {
  fem::ElementGeometry geometry;
  if (!fem::computeGeometry({nodes.x[t[0]], nodes.x[t[1]], nodes.x[t[2]]}, geometry))
    return Tensor::Zero();
  return fem::strainRate(geometry, {nodes.u[t[0]], nodes.u[t[1]], nodes.u[t[2]]});
}

}  // namespace

WallForce forceOnWall(const CaseState& state, const TriangleProperty& viscosity,
                      const TriangleProperty& density, const Vector& bodyForce,
                      const std::function<bool(std::size_t segment)>& selected,
                      const fem::WallConditions* walls) {
  const Nodes& nodes = state.nodes;
  const std::vector<Segment>& segments = state.wallSegments;
  // The nodes whose tangential traction their wall condition gives: the rotated ones.
  std::vector<fem::NodeConstraint> constraints;
  if (walls && walls->anySlip()) constraints = walls->constraints(nodes);
  const auto rotated = [&](int v) {
    return !constraints.empty() && constraints[std::size_t(v)].isRotated();
  };

  // The nodes of the selected segments, numbered 0..; only their reactions are needed. Each
  // carries its reaction R, the part E of it that the wall triangles' stress gives, and the
  // wetted length W of its segments (over which the rest R - E is shared out).
  struct WallNode {
    Vector reaction = Vector::Zero(), elementStress = Vector::Zero();
    Vector friction = Vector::Zero();   // a rotated node's: its condition's tangential part
    double wetted = 0.0, length = 0.0;  // its wetted segments', all its segments' length
  };
  std::vector<int> index(nodes.size(), -1);
  std::vector<WallNode> wall;
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (selected(s))
      for (const int v : segments[s])
        if (index[std::size_t(v)] < 0)
          index[std::size_t(v)] = int(wall.size()), wall.emplace_back();
  WallForce result;
  if (wall.empty()) return result;
  std::unordered_map<std::uint64_t, std::size_t> segmentOf;  // edge -> its segment
  segmentOf.reserve(2 * segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& g = segments[s];
    segmentOf.emplace(edgeKey(g[0], g[1]), s);
    const double length = (nodes.x[g[1]] - nodes.x[g[0]]).norm();
    for (const int v : g)
      if (const int k = index[std::size_t(v)]; k >= 0) wall[std::size_t(k)].length += length;
  }

  // Per wetted segment (a triangle's edge on the wall) of the selection: its ends and length,
  // to add each end's share of the rest once all is summed.
  struct WettedSide {
    int a, b;
    double length;
  };
  std::vector<WettedSide> wetted;
  Vector normalSum = Vector::Zero();

  fem::ElementPositions x;
  fem::ElementVelocities u;
  fem::ElementVector y, r;
  fem::ElementGeometry geometry;
  for (std::size_t e = 0; e < state.triangles.size(); ++e) {
    const Triangle& t = state.triangles[e];
    if (index[std::size_t(t[0])] < 0 && index[std::size_t(t[1])] < 0 &&
        index[std::size_t(t[2])] < 0)
      continue;
    for (int k = 0; k < 3; ++k) {
      x[k] = nodes.x[t[k]];
      u[k] = nodes.u[t[k]];
      y.segment<dim>(fem::localDof(k, 0)) = u[k];
      y(fem::localDof(k, fem::pressureComponent)) = nodes.p[t[k]];
    }
    if (!fem::computeGeometry(x, geometry)) continue;  // a degenerate triangle carries nothing
    // The momentum rows f - K y of the step's element at the wall nodes: what the wall must
    // supply to hold them (their inertia is zero: u = u^n = 0 there, or normal to the wall at
    // a slip node, so u^n = u is given and dt does not matter).
    fem::ElementCoefficients c;
    c.density = density(e);
    c.viscosity = viscosity(e);
    c.dt = 1.0;
    c.inertiaInStabilization = false;
    fem::computeElementResidual(geometry, c, bodyForce, u, y, r);
    for (int k = 0; k < 3; ++k)
      if (const int w = index[std::size_t(t[k])]; w >= 0)
        wall[std::size_t(w)].reaction += r.segment<dim>(fem::localDof(k, 0));

    // The wall triangles' stress on their wall edges (the element stress force).
    const Tensor tau = 2.0 * c.viscosity * fem::strainRate(geometry, u);
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (!nodes.isWall(a) || !nodes.isWall(b)) continue;
      const auto found = segmentOf.find(edgeKey(a, b));
      if (found == segmentOf.end()) continue;
      // Counter-clockwise triangle: the outward normal of edge a -> b is its right side.
      const Vector edge = nodes.x[b] - nodes.x[a];
      const double length = edge.norm();
      if (!(length > 0)) continue;
      const Vector normal(edge.y() / length, -edge.x() / length);
      // p linear along the edge against each end's hat function: L (2 p_a + p_b) / 6.
      const Vector pressureA = length * (2 * nodes.p[a] + nodes.p[b]) / 6 * normal;
      const Vector pressureB = length * (nodes.p[a] + 2 * nodes.p[b]) / 6 * normal;
      const Vector viscousHalf = -0.5 * length * (tau * normal);
      Vector viscousA = viscousHalf, viscousB = viscousHalf;
      if (rotated(a) || rotated(b)) {
        // At a slip or freeSlip node the tangential part is its condition's: the slip law's
        // friction (the fluid drags the wall along its slip, c(u_t) u_t per length), none at
        // a freeSlip node; a held end keeps the element stress's.
        const bool friction = walls->hasFriction(nodes, a, b);
        const Vector along = edge / length;
        for (auto [v, viscous] : {std::pair<int, Vector*>{a, &viscousA}, {b, &viscousB}}) {
          if (!rotated(v)) continue;
          *viscous -= viscous->dot(along) * along;
          const fem::NodeConstraint& constraint = constraints[std::size_t(v)];
          const Vector tangent(-constraint.normal.y(), constraint.normal.x());
          const fem::SlipLaw* law = (*walls)[nodes.patch[v]].friction();
          if (friction && law) {
            const double slip = nodes.u[v].dot(tangent);
            const Vector drag = 0.5 * length * law->coefficient(slip) * slip * tangent;
            *viscous += drag;
            if (const int w = index[std::size_t(v)]; w >= 0) wall[std::size_t(w)].friction += drag;
          }
        }
      }
      for (auto [v, part] :
           {std::pair<int, Vector>{a, pressureA + viscousA}, {b, pressureB + viscousB}})
        if (const int w = index[std::size_t(v)]; w >= 0) {
          wall[std::size_t(w)].elementStress += part;
          wall[std::size_t(w)].wetted += length;
        }
      if (!selected(found->second)) continue;
      wetted.push_back({a, b, length});
      result.pressure += pressureA + pressureB;
      result.viscous += viscousA + viscousB;
      result.wettedLength += length;
      normalSum += length * normal;
    }
  }

  // A rotated node holds only its normal velocity: the wall takes the normal part of its
  // reaction, and along the wall the friction of its condition, which its tangential row
  // balances (the pressure's push along a kinked wall is taken out there, doc/theory.md,
  // "Boundary conditions").
  if (!constraints.empty())
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      const int w = index[v];
      if (w < 0 || !rotated(int(v))) continue;
      WallNode& node = wall[std::size_t(w)];
      const Vector& n = constraints[v].normal;
      node.reaction = node.reaction.dot(n) * n + node.friction;
    }

  // Each segment's force: its ends' element stress parts, and a share of each end's rest
  // R - E in proportion to its length among the end's wetted segments (among all its
  // segments for an end in a triangle but on no wetted segment: a front touching a wall).
  for (const WettedSide& side : wetted)
    for (const int v : {side.a, side.b}) {
      const WallNode& node = wall[std::size_t(index[std::size_t(v)])];
      result.correction += side.length / node.wetted * (node.reaction - node.elementStress);
    }
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (!selected(s)) continue;
    const double length = (nodes.x[segments[s][1]] - nodes.x[segments[s][0]]).norm();
    for (const int v : segments[s]) {
      const WallNode& node = wall[std::size_t(index[std::size_t(v)])];
      if (node.wetted == 0 && node.length > 0)
        result.correction += length / node.length * node.reaction;
    }
  }
  result.total = result.pressure + result.viscous + result.correction;
  if (normalSum.norm() > 0) result.normal = normalSum.normalized();
  return result;
}

int segmentPatch(const Nodes& nodes, const Segment& segment) {
  return std::max(nodes.patch[segment[0]], nodes.patch[segment[1]]);
}

double triangleDensity(const CaseState& state, const TransportProperties& transport,
                       std::size_t triangle) {
  const Nodes& nodes = state.nodes;
  std::array<int, 3> law;
  std::array<double, 3> density;
  std::size_t particles = 0;
  for (const int v : state.triangles[triangle]) {
    if (nodes.isWall(v)) continue;
    law[particles] = nodes.material[v];
    density[particles++] = transport.materials.at(std::size_t(nodes.material[v])).law->density();
  }
  if (particles == 0) return 0.0;
  return elementDensity({law.data(), particles}, {density.data(), particles});
}

double triangleViscosity(const CaseState& state, const TransportProperties& transport,
                         std::size_t triangle) {
  const Nodes& nodes = state.nodes;
  const Triangle& t = state.triangles[triangle];
  // As the step solver's element: the pressure is the mean over the triangle's nodes, and
  // the element takes the stress of its particles' majority law (materials/ElementMaterial).
  // (The solver's laws saw the start of the step's pressure, StepSettings::lawPressure; a
  // time folder holds the end's: the two differ by one step's change.)
  double pressure = 0;
  for (int v : t) pressure += nodes.p[v];
  pressure /= 3;
  const Tensor strainRate = strainRateOf(nodes, t);
  std::array<int, 3> law;
  std::array<StressResponse, 3> response;
  std::vector<double> history, updated;
  std::size_t particles = 0;
  for (int v : t) {
    if (nodes.isWall(v)) continue;
    law[particles] = nodes.material[v];
    const ConstitutiveLaw& l = *transport.materials.at(std::size_t(law[particles])).law;
    history.assign(std::size_t(l.historySize()), 0.0);
    updated.assign(history.size(), 0.0);
    response[particles++] = l.evaluate(strainRate, 0.0, pressure, 0.0, history, updated);
  }
  if (particles == 0) return 0.0;
  return elementStress({law.data(), particles}, {response.data(), particles}).viscosity;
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
          Dictionary::fromFile(context.caseDir / "constant" / "transportProperties"))),
      bodyForce_(BodyForce::read(context.caseDir)) {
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
  if (const Dictionary* box = dict.findDict("box")) box_ = readBox(*box);
  const auto wallConditions = context.caseDir / "constant" / "wallConditions";
  if (std::filesystem::exists(wallConditions))
    wallConditionsDict_ = Dictionary::fromFile(wallConditions);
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
  checkSelection(dict, readTimeFolder(context.caseDir / context.startTimeName));
}

void ImpactForce::checkSelection(const Dictionary& dict, const CaseState& start) const {
  // The walls never move, so the start folder's segments are those of every step: a part
  // that selects none of a patch's segments is refused here, before any result is written or
  // replaced, rather than giving a force of zero at every step.
  const std::vector<bool> selected = selection(start);
  std::vector<int> count(start.nodes.patchNames.size(), 0), chosen(count.size(), 0);
  std::vector<BoundingBox> extent(count.size(),
                                  BoundingBox{Vector::Constant(1e300), Vector::Constant(-1e300)});
  for (std::size_t k = 0; k < start.wallSegments.size(); ++k) {
    const int patch = segmentPatch(start.nodes, start.wallSegments[k]);
    if (patch < 0 || patch >= int(count.size())) continue;
    ++count[std::size_t(patch)];
    chosen[std::size_t(patch)] += selected[k];
    for (const int v : start.wallSegments[k]) {
      extent[std::size_t(patch)].min = extent[std::size_t(patch)].min.cwiseMin(start.nodes.x[v]);
      extent[std::size_t(patch)].max = extent[std::size_t(patch)].max.cwiseMax(start.nodes.x[v]);
    }
  }
  for (std::size_t k = 0; k < patches_.size(); ++k) {
    const std::size_t patch = std::size_t(patches_[k]);
    if (chosen[patch] > 0) continue;
    const std::string name = "patch '" + patchNames_[k] + "'";
    if (count[patch] == 0)
      dict.error("patches", name +
                                " has no wall segments of its own (its nodes belong to the "
                                "patches it meets); expected a patch with at least one segment");
    const std::string last = std::to_string(count[patch] - 1);
    if (segments_ && segments_->first > count[patch] - 1)
      dict.error("segments", "no segment (" + std::to_string(segments_->first) + " " +
                                 std::to_string(segments_->second) + ") in " + name +
                                 ", which has " + std::to_string(count[patch]) +
                                 " segments; expected (first last) within 0 to " + last);
    dict.error("box", "no segment of " + name +
                          (segments_ ? " in segments (" + std::to_string(segments_->first) + " " +
                                           std::to_string(segments_->second) + ")"
                                     : std::string()) +
                          " has its middle in the box; expected a box that meets the patch, " +
                          "whose segments 0 to " + last + " span " + vectorText(extent[patch].min) +
                          " to " + vectorText(extent[patch].max));
  }
}

std::vector<bool> ImpactForce::selection(const CaseState& state) const {
  std::vector<bool> selected(state.wallSegments.size(), false);
  // Each segment's number along its patch's polyline: the segments of a wall come in order.
  std::vector<int> number(state.nodes.patchNames.size(), 0);
  for (std::size_t k = 0; k < state.wallSegments.size(); ++k) {
    const Segment& s = state.wallSegments[k];
    const int patch = segmentPatch(state.nodes, s);
    const int along = patch >= 0 && patch < int(number.size()) ? number[patch]++ : -1;
    if (std::find(patches_.begin(), patches_.end(), patch) == patches_.end()) continue;
    if (segments_ && (along < segments_->first || along > segments_->second)) continue;
    if (box_) {
      const Vector middle = 0.5 * (state.nodes.x[s[0]] + state.nodes.x[s[1]]);
      if ((middle.array() < box_->min.array()).any() || (middle.array() > box_->max.array()).any())
        continue;
    }
    selected[k] = true;
  }
  return selected;
}

void ImpactForce::open(const CaseState& state, const std::vector<bool>& selected,
                       const WallForce& first) {
  // The normal of Fn: given, else the wetted segments' normal out of the fluid, else the
  // selected segments' left normal along their polylines (a dry wall at the start).
  Vector normal = normal_ ? *normal_ : first.normal;
  if (normal == Vector::Zero()) {
    for (std::size_t k = 0; k < state.wallSegments.size(); ++k)
      if (selected[k]) {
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
  // The walls never move: their conditions, built once, hold for every step and folder.
  if (wallConditionsDict_ && !walls_)
    walls_ = fem::WallConditions::read(&*wallConditionsDict_, state);
  // Only the wetted triangles of the selected segments are asked for their viscosity.
  const std::vector<bool> selected = selection(state);
  const WallForce force = forceOnWall(
      state, [&](std::size_t e) { return triangleViscosity(state, transport_, e); },
      [&](std::size_t e) { return triangleDensity(state, transport_, e); },
      bodyForce_.at(state.time), [&](std::size_t k) { return selected[k]; },
      walls_ ? &*walls_ : nullptr);
  if (!file_) open(state, selected, force);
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
