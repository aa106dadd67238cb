#pragma once
// Wave gauges: the free-surface elevation of a material at fixed positions x over time.
// At a gauge x the elevation is the highest point, on the vertical line through x, of the
// material's meshed region: the top of the material's triangles that the line crosses (a
// triangle is the material's when at least half of its particles are). For water at rest
// it is the still-water level exactly; under a breaking wave it is the crest, spray in the
// mesh included; -infinity where the line meets none of the material (a dry gauge).
//
//   gauges { type surfaceElevation; material water; x (0.1 0.2 0.3); surface highest; }
//
// `surface column` reads instead the highest point of the material in the lowest unbroken
// stretch of mesh on that line, whatever its materials: the water standing on the bed (or
// on a slide's deposit), without a sheet of spray or a plunging jet that is in the mesh
// above a gap of air (a landslide impact throws such sheets far over the gauges; a wave
// gauge in a flume reads the column). Both agree wherever the line crosses the fluid once
// and the material is on top.
//
// Writes postProcessing/<name>/<startTime>/elevation.dat: time and one column per gauge [m].
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

enum class GaugeSurface { highest, column };

// The elevation at each of `gauges` (see above).
std::vector<double> surfaceElevation(const Nodes& nodes, const std::vector<Triangle>& triangles,
                                     int material, const std::vector<double>& gauges,
                                     GaugeSurface surface = GaugeSurface::highest);

class SurfaceElevation : public FunctionObject {
 public:
  SurfaceElevation(const std::string& name, const Dictionary& dict, const FunctionContext& context);
  void execute(const CaseState& state) override;
  void flush() const override { file_.flush(); }
  std::string progress() const override;

 private:
  int material_;
  std::vector<double> gauges_;
  GaugeSurface surface_;
  DataFile file_;
  std::vector<double> last_;
};

}  // namespace pfem
