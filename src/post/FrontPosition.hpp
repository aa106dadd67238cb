#pragma once
// The leading edge of a material along a direction: max of (x - origin) . direction over
// the particles of its main body (optionally only those inside a box `region`). For the
// dam break this is the surge front of Martin & Moyce (1952); with direction (0 1) and a
// narrow region at a wall it is the free-surface elevation there (sloshing, run-up).
//
// The main body is the largest set of the material's particles joined by mesh edges
// between two of them (wall nodes do not join). Spray that lands ahead of a surge and
// meshes with the bed's wall nodes is not part of it until the surge reaches it: the
// experiments measure the leading edge of the continuous water, and counting such a drop
// makes the front jump forward by several particle spacings. `particles meshed;` counts
// every particle in the mesh instead (isolated ones are never counted).
//
//   front { type frontPosition; material water; direction (1 0); origin (0 0);
//           particles mainBody;   // mainBody | meshed
//           region { min (0 0); max (0.01 1); } }
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

// For each node: whether it is a particle of `material` in the largest (by particle count)
// set of them joined by triangle edges between two such particles. All false when the
// material has no meshed particle.
std::vector<char> mainBody(const Nodes& nodes, const std::vector<Triangle>& triangles,
                           int material);

// Over the particles of `material` that are meshed (not isolated) and, when `counted` is
// not empty, counted[i] is true; -infinity when there is none.
double frontPosition(const Nodes& nodes, int material, const Vector& origin,
                     const Vector& direction, const std::vector<char>& counted = {},
                     const Vector& regionMin = Vector::Constant(-1e300),
                     const Vector& regionMax = Vector::Constant(1e300));

class FrontPosition : public FunctionObject {
 public:
  FrontPosition(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;

 private:
  int material_;
  bool mainBodyOnly_;
  Vector origin_, direction_;
  Vector regionMin_ = Vector::Constant(-1e300), regionMax_ = Vector::Constant(1e300);
  DataFile file_;
  double last_ = 0.0;
};

}  // namespace pfem
