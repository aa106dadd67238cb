#pragma once
// The leading edge of a material along a direction: max over its particles that are in
// the mesh (isolated spray excluded) of (x - origin) . direction. For the dam break this
// is the surge front of Martin & Moyce (1952).
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

// -infinity when the material has no meshed particle.
double frontPosition(const Nodes& nodes, int material, const Vector& origin,
                     const Vector& direction);

class FrontPosition : public FunctionObject {
 public:
  FrontPosition(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;

 private:
  int material_;
  Vector origin_, direction_;
  DataFile file_;
  double last_ = 0.0;
};

}  // namespace pfem
