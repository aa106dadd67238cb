#pragma once
// The parts of system/pfemSolution that the time loop reads (the step solver reads
// `nonlinear`, `linear` and `stabilization` itself, see StepSettings):
//
//   remeshing
//   {
//       alpha            1.3;   // keep a triangle if circumradius < alpha h
//       qualityDrop      0.5;   // remesh when an element's shape quality falls below this
//                               // fraction of its quality when it was made ...
//       minQuality       0.05;  // ... or below this, or when it is inverted
//       contactDistance  0.8;   // ... or when a boundary particle comes this close (times h)
//                               // to a node it is not connected to (new contact)
//       maxStepsBetweenRemeshes 20;
//       minParticleDistance 0.1;  // at a remesh, merge interior particles closer than this
//                                 // (times h; the boundary's pairs only within 0.1 h)
//       maxEdgeLength    1.5;   // ... and add one in the middle of longer interior edges
//                               // (times h; below 2 alpha, the longest edge alpha keeps)
//       remeshEveryStep  no;    // the classic PFEM choice; costs a triangulation per step
//   }
//   timeStepping { minDeltaT 1e-7; maxIncrease 1.2; }
//   walls { clearance 0.15; }  // a particle never ends a step closer than clearance h to a
//                              // wall; more than mesh/ParticleSpacing's boundaryMergeDistance
//                              (0.1),
//                              // or a particle the guard holds off a wall is removed at the
//                              // next wall node it passes
//   domain { min (-1 -1); max (2 2); } // particles leaving it are removed (default: the
//                                      // walls' bounding box grown by a quarter of its size,
//                                      // at least a sixteenth of its largest size each side)
//   volumeCorrection { active yes; relaxationSteps 3; }  // see solve/VolumeCorrection.hpp
#include <optional>

#include "core/Vector.hpp"
#include "io/Dictionary.hpp"
#include "mesh/RemeshingControls.hpp"

namespace pfem {

struct TimeStepControls {
  double minDeltaT = 1e-7;
  double maxIncrease = 1.2;
};

struct DomainBox {
  Vector min, max;
  bool contains(const Vector& x) const {
    return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
  }
};

struct VolumeCorrectionControls {
  bool active = true;
  double relaxationSteps = 3;  // the volume error decays over this many (Courant) steps
};

struct PfemSolutionControls {
  RemeshingControls remeshing;
  TimeStepControls timeStepping;
  double wallClearance = 0.15;
  std::optional<DomainBox> domain;
  VolumeCorrectionControls volumeCorrection;

  // Also checks the top-level keys of pfemSolution (those of StepSettings included).
  static PfemSolutionControls read(const Dictionary& pfemSolution);
};

}  // namespace pfem
