#pragma once
// The centroid of a material as the mesh sees it: sum of triangle centroids weighted by
// the material's share of each triangle's area (as in the volume audit). A global,
// noise-free signal of a sloshing mode (its horizontal component oscillates at the mode's
// period) or of a slide's travel.
//
//   centre { type centreOfMass; material water; }
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

// The centroid of `material`; (NaN, NaN) when it has no meshed area.
Vector centreOfMass(const Nodes& nodes, const std::vector<Triangle>& triangles, int material);

class CentreOfMass : public FunctionObject {
 public:
  CentreOfMass(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;

 private:
  int material_;
  DataFile file_;
  Vector last_ = Vector::Zero();
};

}  // namespace pfem
