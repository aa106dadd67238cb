#include "fem/WallConditions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "fem/DofNumbering.hpp"
#include "io/NameTable.hpp"

namespace pfem::fem {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

using Reader = std::shared_ptr<const WallCondition> (*)(const Dictionary&);

const NameTable<Reader>& wallTypes() {
  static const NameTable<Reader> table(
      "type",
      {{NoSlip::typeName,
        [](const Dictionary& dict) -> std::shared_ptr<const WallCondition> {
          dict.checkKeys({"type"});
          return std::make_shared<NoSlip>();
        }},
       {Slip::typeName,
        [](const Dictionary& dict) -> std::shared_ptr<const WallCondition> {
          return std::make_shared<Slip>(Slip::read(dict));
        }},
       {FreeSlip::typeName, [](const Dictionary& dict) -> std::shared_ptr<const WallCondition> {
          dict.checkKeys({"type"});
          return std::make_shared<FreeSlip>();
        }}});
  return table;
}

const std::shared_ptr<const WallCondition>& noSlip() {
  static const std::shared_ptr<const WallCondition> condition = std::make_shared<NoSlip>();
  return condition;
}

// The constraint of a node whose normal velocity is held and tangential one free.
NodeConstraint slipConstraint(const Vector& normal, bool corner) {
  if (corner || normal == Vector::Zero()) return {NodeConstraint::velocity};
  return {NodeConstraint::normalVelocity, normal};
}

std::pair<std::int64_t, std::int64_t> ordered(std::int64_t a, std::int64_t b) {
  return a < b ? std::pair(a, b) : std::pair(b, a);
}

}  // namespace

double SlipLaw::coefficient(double tangentialVelocity) const {
  if (!(tau0 > 0.0)) return inverseBeta;
  return inverseBeta + tau0 / std::max(std::abs(tangentialVelocity), stickVelocity);
}

NodeConstraint FreeSlip::constraint(const Vector& normal, bool corner) const {
  return slipConstraint(normal, corner);
}

Slip::Slip(double beta, double tau0, double stickVelocity)
    : beta_(beta), law_{beta > 0 ? 1.0 / beta : 0.0, tau0, stickVelocity} {}

Slip Slip::read(const Dictionary& dict) {
  dict.checkKeys({"type", "beta", "tau0", "stickVelocity"});
  const double beta = dict.getDimensioned("beta", dimensions::slipCoefficient);
  if (!(beta >= 0.0) || !std::isfinite(beta))
    dict.error("beta", "the slip coefficient beta must be >= 0 [m/(Pa s)] (0: noSlip), found " +
                           number(beta));
  const double tau0 = dict.getDimensionedOrDefault("tau0", dimensions::pressure, 0.0);
  if (!(tau0 >= 0.0) || !std::isfinite(tau0))
    dict.error("tau0", "the threshold stress tau0 must be >= 0 [Pa], found " + number(tau0));
  const double stick =
      dict.getDimensionedOrDefault("stickVelocity", dimensions::velocity, defaultStickVelocity);
  if (!(stick > 0.0) || !std::isfinite(stick))
    dict.error("stickVelocity", "the stick velocity must be > 0 [m/s], found " + number(stick));
  return Slip(beta, tau0, stick);
}

NodeConstraint Slip::constraint(const Vector& normal, bool corner) const {
  if (!(beta_ > 0)) return {NodeConstraint::velocity};  // beta = 0: no slip
  return slipConstraint(normal, corner);
}

WallConditions::WallConditions(const std::vector<std::string>& patchNames)
    : conditions_(patchNames.size(), noSlip()) {}

WallConditions WallConditions::read(const Dictionary* dict, const CaseState& state) {
  const std::vector<std::string>& patchNames = state.nodes.patchNames;
  WallConditions conditions(patchNames);
  if (!dict) return conditions;
  std::vector<std::string> allowed{"FoamFile"};
  allowed.insert(allowed.end(), patchNames.begin(), patchNames.end());
  dict->checkKeys(allowed);
  for (std::size_t patch = 0; patch < patchNames.size(); ++patch)
    if (const Entry* entry = dict->findEntry(patchNames[patch])) {
      const Dictionary& condition = entry->dict();
      conditions.conditions_[patch] = wallTypes().select(condition, "type")(condition);
      if (conditions.conditions_[patch]->type() != NoSlip::typeName) conditions.anySlip_ = true;
    }
  if (!conditions.anySlip_) return conditions;

  conditions.normals_ = WallNormals(state);
  const Nodes& nodes = state.nodes;
  for (const Segment& s : state.wallSegments) {
    conditions.segments_.insert(ordered(nodes.id[s[0]], nodes.id[s[1]]));
    for (int end = 0; end < 2; ++end) {
      auto [it, added] =
          conditions.alongWall_.try_emplace(nodes.id[s[end]], std::array<std::int64_t, 2>{-1, -1});
      std::array<std::int64_t, 2>& along = it->second;
      if (along[0] < 0)
        along[0] = nodes.id[s[1 - end]];
      else if (along[1] < 0)
        along[1] = nodes.id[s[1 - end]];
    }
    const int patch = nodes.patch[s[0]];
    if (patch == nodes.patch[s[1]] && conditions[patch].friction())
      conditions.frictionSegments_.insert(ordered(nodes.id[s[0]], nodes.id[s[1]]));
  }
  return conditions;
}

const WallCondition& WallConditions::operator[](int patch) const {
  return patch >= 0 && patch < static_cast<int>(conditions_.size()) ? *conditions_[patch]
                                                                    : *noSlip();
}

std::vector<NodeConstraint> WallConditions::constraints(const Nodes& nodes) const {
  std::vector<NodeConstraint> result(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes.isWall(n)) {
      const WallCondition& condition = (*this)[nodes.patch[n]];
      result[n] = anySlip_ ? condition.constraint(normals_.normal(nodes.id[n]),
                                                  normals_.isCorner(nodes.id[n]))
                           : condition.constraint(Vector::Zero(), true);
    } else if (nodes.flags[n] & NodeFlag::freeSurface) {
      result[n].fixed = NodeConstraint::pressure;  // traction-free surface
    }
  }
  return result;
}

SlipBoundary WallConditions::slipBoundary(const Nodes& nodes,
                                          const std::vector<Triangle>& triangles,
                                          const std::vector<NodeConstraint>& constraints) const {
  SlipBoundary boundary;
  if (!anySlip_) return boundary;
  std::map<int, WallFriction> byNode;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (!nodes.isWall(a) || !nodes.isWall(b) ||
          (!constraints[a].isRotated() && !constraints[b].isRotated()))
        continue;
      const auto segment = ordered(nodes.id[a], nodes.id[b]);
      if (!segments_.contains(segment)) continue;
      const Vector along = nodes.x[b] - nodes.x[a];
      const double length = along.norm();
      Vector normal(-along.y() / length, along.x() / length);
      if (normal.dot(nodes.x[c] - nodes.x[a]) < 0) normal = -normal;
      boundary.edges.push_back({a, b, length, normal});
      if (!frictionSegments_.contains(segment)) continue;
      for (int end : {a, b}) {
        if (!constraints[end].isRotated()) continue;  // a corner: held
        const SlipLaw* law = (*this)[nodes.patch[end]].friction();
        if (!law) continue;
        WallFriction& f = byNode[end];
        f.node = end;
        f.length += 0.5 * length;
        f.law = *law;
      }
    }
  boundary.friction.reserve(byNode.size());
  for (const auto& [node, f] : byNode) boundary.friction.push_back(f);
  return boundary;
}

bool WallConditions::hasFriction(const Nodes& nodes, int a, int b) const {
  return frictionSegments_.contains(ordered(nodes.id[a], nodes.id[b]));
}

void WallConditions::startArrivingSlipNodes(Nodes& nodes, const std::vector<Triangle>& triangles,
                                            const std::vector<NodeConstraint>& constraints) const {
  if (!anySlip_) return;
  std::map<int, std::pair<Vector, int>> sums;  // node -> (sum of particle velocities, count)
  for (const Triangle& t : triangles)
    for (int a : t) {
      if (!constraints[a].isRotated() || nodes.u[a] != Vector::Zero()) continue;
      auto& [sum, count] = sums.try_emplace(a, Vector::Zero(), 0).first->second;
      for (int b : t)
        if (!nodes.isWall(b)) {
          sum += nodes.u[b];
          ++count;
        }
    }
  for (const auto& [node, sum] : sums) {
    if (sum.second == 0) continue;
    const Vector& n = constraints[node].normal;
    const Vector tangent(-n.y(), n.x());
    nodes.u[node] = tangent.dot(sum.first / sum.second) * tangent;
  }
}

std::vector<WallNeighbours> WallConditions::neighboursAlongWalls(
    const Nodes& nodes, const std::vector<NodeConstraint>& constraints) const {
  std::vector<WallNeighbours> result;
  if (!anySlip_) return result;
  std::unordered_map<std::int64_t, int> indexOf;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (nodes.isWall(n)) indexOf.emplace(nodes.id[n], static_cast<int>(n));
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (!constraints[n].isRotated()) continue;
    WallNeighbours w;
    w.node = static_cast<int>(n);
    if (const auto it = alongWall_.find(nodes.id[n]); it != alongWall_.end())
      for (int k = 0; k < 2; ++k)
        if (const auto found = indexOf.find(it->second[k]); found != indexOf.end())
          w.along[k] = found->second;
    result.push_back(w);
  }
  return result;
}

void departureVelocities(const std::vector<WallNeighbours>& along, const DofNumbering& dofs,
                         const Nodes& nodes, double dt, std::vector<Vector>& velocity) {
  for (const WallNeighbours& w : along) {
    const int a = w.node;
    if (!dofs.isActive(a)) continue;
    const Vector n = dofs.normal(a);
    if (n == Vector::Zero()) continue;
    const Vector t(-n.y(), n.x());
    const double travel = dt * t.dot(nodes.u[a]);  // along t in the step
    if (travel == 0.0) continue;
    // The neighbour upstream: the one behind the node along its motion.
    int upstream = -1;
    double best = 0.0;
    for (int b : w.along) {
      if (b < 0) continue;
      const double behind = -(nodes.x[b] - nodes.x[a]).dot(t) * (travel > 0 ? 1.0 : -1.0);
      if (behind > best) best = behind, upstream = b;
    }
    if (upstream < 0 || !dofs.isActive(upstream)) continue;  // dry upstream: its own value
    const double fraction =
        std::min(1.0, std::abs(travel) / (nodes.x[upstream] - nodes.x[a]).norm());
    const Vector departure = (1.0 - fraction) * nodes.u[a] + fraction * nodes.u[upstream];
    velocity[a] = t.dot(departure) * t;
  }
}

}  // namespace pfem::fem
