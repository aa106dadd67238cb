#pragma once
// The `remeshing` controls of system/pfemSolution (read by solve/PfemSolutionControls, whose
// header shows the dictionary): they live with the mesh code that uses them.
#include <string>

#include "io/Dictionary.hpp"

namespace pfem {

// The one range of alpha that the solver and blockPfemMesh accept: alpha at `key` of `dict`
// (or `fallback` when absent), InputError at the key unless it is a number >= 1/sqrt(2)
// (below that even the triangles of a square lattice are rejected).
double readAlpha(const Dictionary& dict, const std::string& key, double fallback);

struct RemeshingControls {
  double alpha = 1.3;
  double qualityDrop = 0.5;
  double minQuality = 0.05;
  double contactDistance = 0.8;
  int maxStepsBetweenRemeshes = 20;
  // Interior pairs merge within 0.1 h, interior edges split from 1.5 h. Fewer particles
  // (0.2-0.3 and 1.8-2.0: 30-40% fewer nodes at damBreak a/32-a/64) would be cheaper, but
  // every merge and split moves mass and momentum a little, and without the volume
  // correction the count is what holds the volume (doc/theory.md, "Particle merging and
  // insertion"; the measurements in benchmarks/scaling/README.md).
  double minParticleDistance = 0.1;
  double maxEdgeLength = 1.5;  // 0: never add particles; below 2 alpha
  bool remeshEveryStep = false;
};

}  // namespace pfem
