#pragma once
// A velocity profile along a line: the meshed velocity field (P1, linear in each triangle)
// sampled at evenly spaced points from `start` to `end`, as OpenFOAM's `sets` function
// object samples a line. Each step adds one row: the time and, at every point, the
// velocity's component along `component` (by default the x axis); NaN where the point lies
// in no triangle (above the free surface, say). For a film on an incline it gives u(y)
// across the layer, which the analytic profiles check (doc/theory.md, "Materials").
//
//   profile { type velocityProfile; start (1 0); end (1 0.1); points 20; component (1 0); }
//
// The points are at the middle of `points` equal pieces of the line (none on its ends,
// which are often a wall and the free surface). Writes
// postProcessing/<name>/<startTime>/profile.dat; its header gives each point's distance
// from `start`.
#include <optional>

#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

// The P1 velocity of the mesh at `point`, or nullopt outside every triangle.
std::optional<Vector> meshVelocityAt(const Nodes& nodes, const std::vector<Triangle>& triangles,
                                     const Vector& point);

class VelocityProfile : public FunctionObject {
 public:
  VelocityProfile(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;

  const std::vector<Vector>& points() const { return points_; }

 private:
  std::vector<Vector> points_;
  Vector component_;
  DataFile file_;
  double lastMax_ = 0.0;
};

}  // namespace pfem
