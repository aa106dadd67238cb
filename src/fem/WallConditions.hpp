#pragma once
// The boundary conditions the step solver reads (doc/theory.md, "Boundary conditions"):
// each wall patch has a condition object, built from the case, that gives each of its
// nodes a constraint; free-surface particles get p = 0. The degree-of-freedom numbering
// takes these constraints (fem/DofNumbering.hpp), not the node flags.
//
// constant/wallConditions (optional; a patch it does not name is noSlip; quoted regex keys
// name several patches):
//   tank     { type noSlip; }                       // u = 0
//   lid      { type freeSlip; }                     // u.n = 0, no tangential traction
//   flume    { type slip; beta 0.01; tau0 0; }      // u.n = 0, paper eq. 4
//   "bank.*" { type slip; beta [-1 2 1 0 0 0 0] 1e-3; tau0 [1 -1 -2 0 0 0 0] 50; }
// slip: u_t = beta (|tau_nt| - tau0) sign(tau_nt) where |tau_nt| > tau0, else u_t = 0,
// imposed as the wall traction tau(u_t) = u_t / beta + tau0 u_t / max(|u_t|, stickVelocity)
// on the fluid's wetted edges of the patch; beta [m/(Pa s)] >= 0 (0: noSlip), tau0 [Pa] >= 0
// (default 0), stickVelocity [m/s] > 0 (default 1e-4): the speed below which a node sticks.
//
// A slip or freeSlip node keeps its velocity unknowns in the wall's (normal, tangent) frame,
// with the normal one fixed to 0 (NodeConstraint::normal); at a corner of the walls
// (fem/WallNormals.hpp) it is held like a noSlip node. Wall nodes never move: a slip node
// carries the velocity of the fluid passing it, whose old value the step takes where that
// fluid was (departureVelocities) or, for a node the mesh has just reached, from the
// fluid arriving there (startArrivingSlipNodes).
#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/CaseState.hpp"
#include "fem/WallNormals.hpp"
#include "io/Dictionary.hpp"

namespace pfem::fem {

// Which values of a node are prescribed (all to zero, so no lifting is needed), and in
// which frame its velocity unknowns are.
struct NodeConstraint {
  std::uint8_t fixed = 0;  // bit c: component c (0..dim-1 the velocity, dim the pressure)
  // Zero: the velocity components are the Cartesian ones. Otherwise the unit wall normal n
  // (into the fluid) of a slip node: component 0 is u.n (fixed), component 1 is u.t with
  // t = (-n.y, n.x) (DofNumbering::toUnknowns).
  Vector normal = Vector::Zero();

  static constexpr std::uint8_t velocity = (1u << dim) - 1;
  static constexpr std::uint8_t normalVelocity = 1u;  // component 0 of a rotated node
  static constexpr std::uint8_t pressure = 1u << dim;
  bool isFixed(int component) const { return fixed & (1u << component); }
  bool isRotated() const { return normal != Vector::Zero(); }
};

// The tangential traction of a slip wall on the fluid (paper eq. 4), in its regularized
// form: tau(u_t) = c(u_t) u_t, against the slip, with the secant coefficient
// c(u_t) = 1/beta + tau0 / max(|u_t|, stickVelocity) [Pa s/m].
struct SlipLaw {
  double inverseBeta = 0.0;    // 1/beta [Pa s / m]
  double tau0 = 0.0;           // threshold stress [Pa]
  double stickVelocity = 0.0;  // [m/s], used only when tau0 > 0
  double coefficient(double tangentialVelocity) const;
  bool dependsOnVelocity() const { return tau0 > 0.0; }
};

// A slip node's share of the wall friction on the current mesh (lumped): half the length
// of each wetted wall segment of its patch that ends at it.
struct WallFriction {
  int node = -1;
  double length = 0.0;  // [m] (per unit width)
  SlipLaw law;
};

// A wetted wall segment (an edge of a triangle that is a wall segment) with a slip node at
// an end: its ends, length and unit normal into the fluid (towards the triangle's third
// node), for the assembler's wall term of the pressure (SystemAssembler).
struct WallEdge {
  int a = -1, b = -1;
  double length = 0.0;
  Vector normal = Vector::Zero();
};

// What a slip wall adds to the system on the current mesh.
struct SlipBoundary {
  std::vector<WallFriction> friction;  // sorted by node
  std::vector<WallEdge> edges;         // in triangle order
  bool empty() const { return friction.empty() && edges.empty(); }
};

// A slip node and its neighbours along the walls (node indices, -1: none).
struct WallNeighbours {
  int node = -1;
  std::array<int, 2> along{-1, -1};
};

class WallCondition {
 public:
  virtual ~WallCondition() = default;
  virtual const std::string& type() const = 0;
  // The constraint of a wall node of this patch (`normal`: its wall normal into the fluid,
  // `corner`: the walls turn there, WallNormals::isCorner).
  virtual NodeConstraint constraint(const Vector& normal, bool corner) const = 0;
  // The friction of the tangential velocity; nullptr when there is none to assemble.
  virtual const SlipLaw* friction() const { return nullptr; }
};

// u = 0 on the wall.
class NoSlip final : public WallCondition {
 public:
  static inline const std::string typeName = "noSlip";
  const std::string& type() const override { return typeName; }
  NodeConstraint constraint(const Vector&, bool) const override {
    return {NodeConstraint::velocity};
  }
};

// u.n = 0, no tangential traction (a frictionless wall).
class FreeSlip final : public WallCondition {
 public:
  static inline const std::string typeName = "freeSlip";
  const std::string& type() const override { return typeName; }
  NodeConstraint constraint(const Vector& normal, bool corner) const override;
};

// u.n = 0 and the friction law SlipLaw (paper eq. 4); beta = 0 is noSlip.
class Slip final : public WallCondition {
 public:
  static inline const std::string typeName = "slip";
  // beta [m/(Pa s)] >= 0, tau0 [Pa] >= 0, stickVelocity [m/s] > 0.
  Slip(double beta, double tau0, double stickVelocity);
  static Slip read(const Dictionary& dict);
  const std::string& type() const override { return typeName; }
  NodeConstraint constraint(const Vector& normal, bool corner) const override;
  const SlipLaw* friction() const override { return beta_ > 0 ? &law_ : nullptr; }
  double beta() const { return beta_; }
  const SlipLaw& law() const { return law_; }

  static constexpr double defaultStickVelocity = 1e-4;  // [m/s]

 private:
  double beta_;
  SlipLaw law_;
};

class WallConditions {
 public:
  // Every patch noSlip (none named: every wall).
  explicit WallConditions(const std::vector<std::string>& patchNames = {});
  // From constant/wallConditions (nullptr: none, all noSlip) and the case's walls (their
  // patches, nodes and segments; the walls never move, so this holds for the whole run).
  // InputError for a key that matches no patch, an unknown type (both with "did you
  // mean"), an unknown key, or a negative beta or tau0.
  static WallConditions read(const Dictionary* dict, const CaseState& state);

  // The condition of patch `patch` (a Nodes::patch index); noSlip beyond the patches read.
  const WallCondition& operator[](int patch) const;
  // Whether some patch is slip or freeSlip (else constraints() rotates nothing and
  // friction() is empty: a scene without slip walls pays nothing for them).
  bool anySlip() const { return anySlip_; }

  // Each node's constraint: a wall node its patch's, a free-surface particle p = 0, others
  // none.
  std::vector<NodeConstraint> constraints(const Nodes& nodes) const;

  // What the slip nodes of `constraints` add on the mesh `triangles`: the friction (for
  // each wall segment of a slip patch, both ends on it, that is an edge of a triangle,
  // half its length to each end) and the wetted wall edges at slip nodes. Empty without
  // slip patches.
  SlipBoundary slipBoundary(const Nodes& nodes, const std::vector<Triangle>& triangles,
                            const std::vector<NodeConstraint>& constraints) const;

  // Whether the wall segment between nodes a and b carries the slip law's friction (its
  // ends on patches with friction; slipBoundary lumps it onto their rotated ends).
  bool hasFriction(const Nodes& nodes, int a, int b) const;

  // A slip wall node that the mesh has just reached carries u = 0 (a dry wall node is at
  // rest), which is not the velocity of the fluid arriving there: such a node (rotated in
  // `constraints`, in a triangle, with u = 0) takes the tangential part of the mean
  // velocity of the particles it shares triangles with, as its u^n.
  void startArrivingSlipNodes(Nodes& nodes, const std::vector<Triangle>& triangles,
                              const std::vector<NodeConstraint>& constraints) const;

  // The neighbours along the walls of each rotated node of `constraints` (for
  // departureVelocities); empty without slip patches.
  std::vector<WallNeighbours> neighboursAlongWalls(
      const Nodes& nodes, const std::vector<NodeConstraint>& constraints) const;

  const WallNormals& normals() const { return normals_; }

 private:
  std::vector<std::shared_ptr<const WallCondition>> conditions_;
  bool anySlip_ = false;
  WallNormals normals_;
  // The wall segments, and those of patches with friction, by the ids of their ends
  // (smaller first); filled only when some patch slips.
  std::set<std::pair<std::int64_t, std::int64_t>> segments_, frictionSegments_;
  // Each wall node's neighbours along its segments, by id (-1: none; a third is ignored).
  std::unordered_map<std::int64_t, std::array<std::int64_t, 2>> alongWall_;
};

// The old velocity u^n of each slip node taken where its fluid was at the start of the step
// (doc/theory.md, "Boundary conditions"): a slip node does not move with its fluid, so its
// inertia term is the time derivative at a fixed point, which needs the convective term;
// it is taken semi-Lagrangian, u^n(x_a - dt u_a^n), interpolated along the wall between
// the node and its upstream neighbour (the node's own value when that neighbour is dry),
// tangentially. `velocity` holds u^n of all nodes and is changed at the nodes of `along`.
class DofNumbering;
void departureVelocities(const std::vector<WallNeighbours>& along, const DofNumbering& dofs,
                         const Nodes& nodes, double dt, std::vector<Vector>& velocity);

}  // namespace pfem::fem
