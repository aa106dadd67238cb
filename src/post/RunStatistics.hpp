#pragma once
// What a solver run counts and where its time goes: steps, remeshes, iterations, retries,
// particles merged, added and removed, each material's volume change through remeshing,
// and the wall time split into meshing, assembly, linear solve and output. It prints the
// progress line of each step and the summary at the end of the run.
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "core/Stopwatch.hpp"
#include "mesh/Remesher.hpp"
#include "post/VolumeAudit.hpp"
#include "solve/AdaptiveStep.hpp"
#include "solve/ParticleMotion.hpp"
#include "solve/VolumeCorrection.hpp"

namespace pfem {

class RunStatistics {
 public:
  // materials: how many the case has; startTime: the time the run starts from (for the
  // estimate of the time left); wall: the clock started when the run began.
  RunStatistics(std::size_t materials, double startTime, const Stopwatch& wall);

  void remeshed(const RemeshReport& report);
  // A step solved (all its attempts), and its particles moved.
  void stepTaken(const StepOutcome& step, const MotionReport& moved);
  void addOutputSeconds(double seconds) { outputSeconds_ += seconds; }

  // The line a step prints: time, step, dt, Courant number, iterations, remesh, the volume
  // drift, wall time and the estimate of what is left, the functions' progress.
  void printProgress(const CaseState& state, double endTime, const StepOutcome& step,
                     double volumeDrift, const std::string& functionProgress, bool written) const;
  // The end-of-run summary. writingSeconds: the writing thread's busy time.
  void printSummary(const CaseState& state, int timePrecision, const VolumeAudit& audit,
                    const VolumeCorrection& volumeCorrection, double writingSeconds) const;

  long steps() const { return steps_; }
  long remeshes() const { return remeshes_; }
  long iterations() const { return iterations_; }
  // Per material: the meshed area the remeshes after the first step added (+) or removed.
  const std::vector<double>& remeshVolumeChange() const { return remeshVolumeChange_; }

 private:
  static void printMemory(std::size_t nodes);
  Stopwatch wall_;
  double startTime_;
  long steps_ = 0, remeshes_ = 0, iterations_ = 0, retries_ = 0, factorizations_ = 0;
  std::size_t removed_ = 0, removedAtWalls_ = 0, wallCorrections_ = 0, merged_ = 0, inserted_ = 0;
  std::vector<double> remeshVolumeChange_;
  double meshingSeconds_ = 0, assemblySeconds_ = 0, linearSolveSeconds_ = 0, outputSeconds_ = 0;
};

}  // namespace pfem
