#pragma once
// How much of a material is in a region: the sand that has passed over a wall, the part of
// a slide that has entered a reservoir. Two measures, because neither is right everywhere:
//
//  - meshed: rho times the material's share of the area of the mesh triangles whose
//    centroid is in the region (as the volume audit and centreOfMass count it). Right for a
//    body the mesh holds (a deposit, a slide); it misses particles in free flight, which no
//    triangle holds.
//  - particles: rho times the sum of h^2 over the material's particles in the region (h the
//    local spacing), the measure the solver uses for the particles that leave the domain
//    (volume.dat's `removed_<material>`). It counts the particles in flight, but it is not
//    conserved: a particle inserted where the flow stretches (mesh/ParticleInsertion) takes
//    the h of its neighbours, adding h^2 that the area did not gain (in granularImpact the
//    sum grows by up to 80% over the run).
//
// So for a deposit take the meshed mass, and the released mass less it for what has gone.
//
//   overtopped
//   {
//       type      massInRegion;
//       material  sand;
//       // the region, one of:
//       box       { min (1 0); max (2 1); }            // an axis-aligned box
//       halfPlane { point (0 0); normal (1 0); }       // (x - point).normal > 0
//       halfPlane { patch obstacle; side right; }      // beyond a straight patch: the side
//                                                      // of the line from its first node to
//                                                      // its last (as its polyline runs)
//       width     0.3;                                 // optional [m]: the mass in kg too
//   }
//
// Writes postProcessing/<name>/<startTime>/massInRegion.dat: time, the meshed mass
// [kg/m], the particle mass [kg/m], the material's particles in the region, the particle
// mass over all its particles [kg/m] and, with a width, the meshed mass in kg.
#include <memory>
#include <optional>
#include <string>

#include "geometry/Polygon.hpp"
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

// A region of the plane: a box or a half-plane.
struct Region {
  std::optional<BoundingBox> box;
  Vector point = Vector::Zero(), normal = Vector::Zero();  // the half-plane, when no box
  bool contains(const Vector& x) const;
};

// rho-free sums for `material` in `region`: its share of the area of the triangles whose
// centroid is in it [m^2] (a triangle's share: its area times the fraction of its particles
// that are of the material); over its particles in it, the sum of h^2 [m^2] and their
// number; and the sum of h^2 over all its particles.
struct RegionContent {
  double meshedArea = 0.0;
  double area = 0.0;
  std::size_t particles = 0;
  double totalArea = 0.0;
};
RegionContent regionContent(const Nodes& nodes, const std::vector<Triangle>& triangles,
                            int material, const Region& region);

// The half-plane on `side` ("left" or "right") of the straight line from the first node of
// patch `patch`'s polyline to its last, from the wall segments (which come in polyline
// order); InputError (at `dict`'s key) when the patch has no segments.
Region halfPlaneBeyondPatch(const CaseState& state, int patch, bool right, const Dictionary& dict);

class MassInRegion : public FunctionObject {
 public:
  MassInRegion(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;
  std::string summary() const override;

 private:
  std::string name_;
  int material_;
  double density_;
  std::optional<Region> region_;  // set at the first step for a patch's half-plane
  int patch_ = -1;
  bool rightSide_ = true;
  std::optional<Dictionary> halfPlaneDict_;  // for errors found at the first step
  std::optional<double> width_;
  DataFile file_;
  double last_ = 0.0, largest_ = 0.0, timeOfLargest_ = 0.0, lastTime_ = 0.0;
};

}  // namespace pfem
