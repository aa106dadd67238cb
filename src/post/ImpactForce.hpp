#pragma once
// The force of the flow on a wall: what a protection wall, a dam or a flume's obstruction
// must carry. For each wall segment that is an edge of a mesh triangle (a wetted segment),
// the triangle's stress sigma = -p I + tau, tau = 2 eta D(u), acts on the wall through the
// segment: the force on the wall is
//
//     F = - ∫ sigma n ds = ∫ (p n - tau n) ds,   n the segment's normal out of the fluid,
//
// with p linear along the segment (its two nodes' values, integrated exactly) and tau
// constant on the triangle (P1 velocity). This is the stress of the discrete solution
// itself: for water at rest it gives the hydrostatic force exactly, and it needs only what a
// time folder holds (positions, u, p, the mesh), so the solver's function object and the
// utility on written folders compute the same number. Per unit out-of-plane width [N/m].
//
// On a slip or freeSlip patch (constant/wallConditions) the tangential traction is the one
// the solver applies there, not the element stress's: the slip law's lumped friction
// (fem/WallConditions.hpp, SlipLaw), c(u_t) u_t on half of each wetted segment at each slip
// node, along the node's wall tangent (none on freeSlip). That is the consistent traction
// of the discrete solution on such a wall: the momentum equations of the mass feel exactly
// it, where the P1 stress of a wall triangle is the one at its centroid, a first-order value
// at the wall (5% low for a film at 10 elements across). A held node of such a patch (a
// corner) and noSlip patches keep the element stress; the normal part is always the
// pressure and the element stress.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/CaseState.hpp"
#include "fem/WallConditions.hpp"
#include "geometry/Polygon.hpp"
#include "materials/TransportProperties.hpp"
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

struct WallForce {
  Vector total = Vector::Zero();     // on the selected segments [N/m]
  Vector pressure = Vector::Zero();  // its part from p
  Vector viscous = Vector::Zero();   // its part from tau
  double wettedLength = 0.0;         // of the selected segments that touch the fluid [m]
  Vector normal = Vector::Zero();    // the selected segments' mean normal out of the fluid
                                     // (length-weighted, unit; zero when none is wetted)
};

// eta [Pa s] of a triangle (an index into state.triangles).
using TriangleViscosity = std::function<double(std::size_t triangle)>;

// Sums over the wall segments (indices into state.wallSegments) for which `selected` is
// true; `viscosity` is asked only for the triangles on those segments. With `walls`, the
// tangential traction at the slip and freeSlip nodes of a segment is their condition's
// (see above); without, every segment's is the element stress's.
WallForce forceOnWall(const CaseState& state, const TriangleViscosity& viscosity,
                      const std::function<bool(std::size_t segment)>& selected,
                      const fem::WallConditions* walls = nullptr);

// The patch a wall segment belongs to: its nodes' patch, the later one where they differ (a
// wall's first node may be the corner node of an earlier wall, which owns it).
int segmentPatch(const Nodes& nodes, const Segment& segment);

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
  std::optional<Dictionary> wallConditionsDict_;  // constant/wallConditions, if the case has it
  std::optional<fem::WallConditions> walls_;      // from it and the walls, at the first step
  std::unique_ptr<DataFile> file_;  // opened at the first step, when the normal is known
  Vector last_ = Vector::Zero();
  double lastTime_ = 0, largest_ = 0, timeOfLargest_ = 0;
};

}  // namespace pfem
