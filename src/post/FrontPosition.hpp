#pragma once
// The leading edge of a material along a direction: max over its particles that are in
// the mesh (isolated spray excluded), optionally only those inside a box `region`, of
// (x - origin) . direction. For the dam break this is the surge front of Martin & Moyce
// (1952); with direction (0 1) and a narrow region at a wall it is the free-surface
// elevation there (sloshing, run-up).
//
//   front { type frontPosition; material water; direction (1 0); origin (0 0);
//           region { min (0 0); max (0.01 1); } }
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

// -infinity when the material has no meshed particle.
double frontPosition(const Nodes& nodes, int material, const Vector& origin,
                     const Vector& direction, const Vector& regionMin = Vector::Constant(-1e300),
                     const Vector& regionMax = Vector::Constant(1e300));

class FrontPosition : public FunctionObject {
 public:
  FrontPosition(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;

 private:
  int material_;
  Vector origin_, direction_;
  Vector regionMin_ = Vector::Constant(-1e300), regionMax_ = Vector::Constant(1e300);
  DataFile file_;
  double last_ = 0.0;
};

}  // namespace pfem
