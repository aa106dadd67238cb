#pragma once
// The force of the flow on a wall: what a protection wall, a dam or a flume's obstruction
// must carry, per unit out-of-plane width [N/m].
//
// It is the reaction of the discrete momentum equations at the wall nodes: the wall node's
// rows of the step's element residual f - K y (fem/P1Element.hpp, computeElementResidual),
//
//     R_a = sum over the triangles at a of  ∫ p ∇N_a - ∫ 2 eta D(u) ∇N_a + ∫ rho b N_a,
//
// which is what the wall must supply to keep its node where it is: the discrete equations at
// the particles hold (up to the solver's tolerance), so the forces on all walls and the
// momentum each step takes from the water balance, Σ_walls R = M b - Σ m_a (u - u^n)/dt
// with the step's lumped masses m_a (what the deforming triangles and the remesher change
// in the masses, and so in Σ m_a u_a, is outside the steps and no force: doc/theory.md,
// "Forces, run-up and gauges"). The wall nodes' inertia is zero (u = u^n = 0, or
// normal to the wall at a slip node), so it needs only what a time folder holds (positions,
// u, p, the mesh) and b: the solver's function object and the utility on written folders
// compute the same number.
//
// Why not the stress of the wall triangles alone, F = ∫ (p n - tau n) ds over the wetted
// segments? Integrated by parts over each triangle, R_a is that stress (lumped to the nodes)
// plus the jumps of the element stress across the triangle edges at a and the triangles'
// residual (A/3)(rho b - ∇p) at a: the momentum of the water in the wall triangles that the
// wall nodes' share of the mass would carry. For water at rest both are zero (p linear,
// tau = 0) and the two agree exactly; in a dam break they do not, and the element stress
// misses the steps' momentum balance by 3.6-4.8% where the reaction meets it to 0.2%
// (tests/validation/test_ImpactForce.cpp).
//
// A nodal reaction has no segment of its own, but a selection (a patch, a segment range, a
// box) is made of segments. So each wetted segment (an edge of a mesh triangle) carries the
// element stress on it, lumped to its two ends (p linear along it against each end's hat
// function, tau constant on its triangle), and each end adds to it a share of the rest of
// its reaction (R_a less the element stress parts of its segments) in proportion to the
// segment's length among the wetted segments at that end. Summed over all segments this is
// Σ R_a; for water at rest the rests vanish and every segment carries its hydrostatic force.
//
// On a slip or freeSlip patch (constant/wallConditions) a rotated node holds only u.n: the
// wall takes the normal part of its reaction, and along the wall the traction the solver
// applies there, the slip law's lumped friction (fem/WallConditions.hpp, SlipLaw),
// c(u_t) u_t on half of each wetted segment at each slip node, along the node's wall tangent
// (none on freeSlip). The momentum equations of the mass feel exactly it, where the P1 stress
// of a wall triangle is the one at its centroid, a first-order value at the wall (5% low for
// a film at 10 elements across). A held node of such a patch (a corner) and noSlip patches
// take their whole reaction.
//
// b is taken at the time of the state: g itself without constant/groundMotion. With ground
// motion the step used the mean of b over the step (fem/BodyForce.hpp); the difference acts
// only on the wall nodes' share of the mass and is of the order of the step. An elastic
// phase's prestress is not in the element residual (a time folder holds the stress after the
// step, not the one the step started from), so its part of the force is left out.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/CaseState.hpp"
#include "fem/BodyForce.hpp"
#include "fem/WallConditions.hpp"
#include "geometry/Polygon.hpp"
#include "materials/TransportProperties.hpp"
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

struct WallForce {
  Vector total = Vector::Zero();     // on the selected segments [N/m]
  Vector pressure = Vector::Zero();  // its part from p on the wetted segments
  Vector viscous = Vector::Zero();   // from tau of their triangles (the slip law's friction)
  // The rest of the reaction (see above): zero for water at rest, where the element stress
  // pressure + viscous is the whole force.
  Vector correction = Vector::Zero();
  double wettedLength = 0.0;       // of the selected segments that touch the fluid [m]
  Vector normal = Vector::Zero();  // the selected segments' mean normal out of the fluid
                                   // (length-weighted, unit; zero when none is wetted)
};

// eta [Pa s] or rho [kg/m^3] of a triangle (an index into state.triangles).
using TriangleProperty = std::function<double(std::size_t triangle)>;

// Sums over the wall segments (indices into state.wallSegments) for which `selected` is
// true; `viscosity` and `density` are asked only for the triangles at their nodes; b the
// body force per unit mass [m/s^2]. With `walls`, a slip or freeSlip node takes its
// condition's tangential traction (see above); without, every wall node is held.
WallForce forceOnWall(const CaseState& state, const TriangleProperty& viscosity,
                      const TriangleProperty& density, const Vector& bodyForce,
                      const std::function<bool(std::size_t segment)>& selected,
                      const fem::WallConditions* walls = nullptr);

// The patch a wall segment belongs to: its nodes' patch, the later one where they differ (a
// wall's first node may be the corner node of an earlier wall, which owns it).
int segmentPatch(const Nodes& nodes, const Segment& segment);

// rho of a triangle as the step solver takes it (materials/ElementMaterial, elementDensity).
double triangleDensity(const CaseState& state, const TransportProperties& transport,
                       std::size_t triangle);

// eta of a triangle as the step solver takes it: its particles' laws at the triangle's strain
// rate and the mean pressure of its nodes, combined by materials/ElementMaterial (the
// majority law). A law's history is not read: an elastic phase's stress is left out of tau.
double triangleViscosity(const CaseState& state, const TransportProperties& transport,
                         std::size_t triangle);

// The force of the flow on walls, each step (or over time folders, computeImpactForce):
//
//   wallForce
//   {
//       type     impactForce;
//       patches  (obstacle);               // one or more patches (walls of blockPfemMeshDict)
//       segments (0 10);                   // optional: the segments first..last of each
//                                          // patch's polyline, counted from 0
//       box      { min (1 0); max (2 1); } // optional: the segments whose middle is in it
//       width    0.2;                      // optional out-of-plane width [m]: forces in N too
//       normal   (1 0);                    // optional: the normal of Fn (default: the
//                                          // selected segments' mean normal out of the fluid)
//   }
//
// Writes postProcessing/<name>/<startTime>/force.dat: time, Fx, Fy, Fn, Ft [N/m] (Ft along
// the normal turned by -90 degrees), and Fx, Fy [N] with a width; the header names the
// patches, the normal and the units. Its summary: the largest |F|, its time, the last F.
class ImpactForce : public FunctionObject {
 public:
  ImpactForce(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override;
  std::string progress() const override;
  std::string summary() const override;

 private:
  // Per wall segment: whether it is one of this function's.
  std::vector<bool> selection(const CaseState& state) const;
  // InputError (at the key of `dict` that is wrong) unless every named patch has a
  // selected segment in `start`.
  void checkSelection(const Dictionary& dict, const CaseState& start) const;
  void open(const CaseState& state, const std::vector<bool>& selected, const WallForce& first);

  std::string name_;
  FunctionContext context_;
  std::vector<std::string> patchNames_;
  std::vector<int> patches_;
  std::optional<std::pair<int, int>> segments_;
  std::optional<BoundingBox> box_;
  std::optional<double> width_;
  std::optional<Vector> normal_;
  TransportProperties transport_;
  BodyForce bodyForce_;                           // constant/g and constant/groundMotion
  std::optional<Dictionary> wallConditionsDict_;  // constant/wallConditions, if the case has it
  std::optional<fem::WallConditions> walls_;      // from it and the walls, at the first step
  std::unique_ptr<DataFile> file_;  // opened at the first step, when the normal is known
  Vector last_ = Vector::Zero();
  double lastTime_ = 0, largest_ = 0, timeOfLargest_ = 0;
};

}  // namespace pfem
