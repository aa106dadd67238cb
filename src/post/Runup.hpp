#pragma once
// Run-up: the highest elevation a material reaches inside a region (the opposite bank of a
// reservoir, a dam's crest, a flume's wall), over time and its maximum so far. Only
// particles in the mesh count: a spray particle counts while it is part of the mesh (in a
// triangle), not while it flies alone (isolated), unless `ignoreIsolated no`.
//
//   runup { type runup; material water;
//           region { min (600 0); max (1000 700); }   // a box, or
//           // region { points ((600 0) (1000 0) (1000 700)); }  a polygon
//           ignoreIsolated yes; }
//
// Writes postProcessing/<name>/<startTime>/runup.dat: time, the elevation now, the maximum
// so far and its time [m, s]; -inf while no particle of the material is in the region.
#include "geometry/Polygon.hpp"
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

// The highest y over the particles of `material` inside `region` (a box given as its 4
// corners is a polygon too), isolated ones only when countIsolated; -infinity for none.
double runupElevation(const Nodes& nodes, int material, const Polygon& region, bool countIsolated);

class Runup : public FunctionObject {
 public:
  Runup(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;

  double maximum() const { return maximum_; }
  double timeOfMaximum() const { return timeOfMaximum_; }

 private:
  int material_;
  Polygon region_;
  bool countIsolated_;
  DataFile file_;
  double last_, maximum_, timeOfMaximum_;
};

}  // namespace pfem
