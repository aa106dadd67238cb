#include "post/RunStatistics.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "io/TimeNames.hpp"
#include "solve/LinearSolver.hpp"

namespace pfem {

RunStatistics::RunStatistics(std::size_t materials, double startTime, const Stopwatch& wall)
    : wall_(wall), startTime_(startTime), remeshVolumeChange_(materials, 0.0) {}

void RunStatistics::remeshed(const RemeshReport& report) {
  merged_ += report.merged;
  removedAtWalls_ += report.removedAtWalls;
  inserted_ += report.inserted;
  // A remesh before the run's first step is none of its doing: at a fresh start it makes
  // the mesh that V0 is measured on.
  if (steps_ > 0)
    for (std::size_t m = 0; m < remeshVolumeChange_.size(); ++m)
      remeshVolumeChange_[m] += report.volumeChange[m];
  meshingSeconds_ += report.seconds;
  ++remeshes_;
}

void RunStatistics::stepTaken(const StepOutcome& step, const MotionReport& moved) {
  for (const RemeshReport& r : step.remeshes) remeshed(r);
  assemblySeconds_ += step.assemblySeconds;
  linearSolveSeconds_ += step.linearSolveSeconds;
  iterations_ += step.iterations;
  factorizations_ += step.factorizations;
  retries_ += step.retries;
  removed_ += moved.removed;
  wallCorrections_ += moved.wallCorrections;
  ++steps_;
}

void RunStatistics::printProgress(const CaseState& state, double endTime, const StepOutcome& step,
                                  double volumeDrift, const std::string& functionProgress,
                                  bool written) const {
  const double elapsed = wall_.seconds();
  const double eta = elapsed * (endTime - state.time) / std::max(state.time - startTime_, 1e-300);
  std::printf(
      "Time = %-10.6g step %-6ld dt %.3e  Co %.3f  iter %d  remesh %-8s dV/V0 %+.2e  "
      "wall %.2f s  ETA %.2f s%s%s\n",
      state.time, steps_, step.dt, step.courant, step.last.iterations,
      step.remeshReason.empty() ? "no" : step.remeshReason.c_str(), volumeDrift, elapsed, eta,
      functionProgress.c_str(), written ? "  [written]" : "");
}

void RunStatistics::printSummary(const CaseState& state, int timePrecision,
                                 const VolumeAudit& audit, const VolumeCorrection& volumeCorrection,
                                 double writingSeconds) const {
  const double total = wall_.seconds();
  std::printf("\nEnd of run at t = %s after %ld steps (%ld step retries)\n",
              timeName(state.time, timePrecision).c_str(), steps_, retries_);
  std::printf("  remeshes            %ld (%.1f%% of steps)\n", remeshes_,
              100.0 * remeshes_ / std::max(steps_, 1L));
  std::printf("  nonlinear iterations %ld (%.2f per step), matrix factorizations %ld\n",
              iterations_, double(iterations_) / std::max(steps_, 1L), factorizations_);
  std::printf(
      "  particles removed   %zu (%zu left the domain, %zu met a wall node), merged %zu, "
      "added %zu, wall corrections %zu; %zu nodes at the end\n",
      removed_ + removedAtWalls_, removed_, removedAtWalls_, merged_, inserted_, wallCorrections_,
      state.nodes.size());
  for (std::size_t m = 0; m < audit.names().size(); ++m)
    std::printf(
        "  volume drift %-10s max %.3e  final %+.3e  (|V - V0|/V0), of which "
        "remeshing %+.3e\n",
        audit.names()[m].c_str(), audit.maxDrift(m), audit.finalDrift(m),
        audit.initial()[m] > 0 ? remeshVolumeChange_[m] / audit.initial()[m] : 0.0);
  for (std::size_t m = 0; m < audit.names().size(); ++m)
    if (audit.removedFraction(m) > 0)
      std::printf("  volume removed %-10s %.3e of V0 left the domain (h^2 per particle)%s\n",
                  audit.names()[m].c_str(), audit.removedFraction(m),
                  volumeCorrection.active() ? "; the correction aims at V0 less it" : "");
  if (volumeCorrection.active())
    for (std::size_t m = 0; m < audit.names().size(); ++m)
      std::printf(
          "  volume correction %-10s asked for %+.3e of V0 over the run (the drift "
          "without it is about the sum of both)\n",
          audit.names()[m].c_str(), volumeCorrection.requested(m));
  const double other =
      total - meshingSeconds_ - assemblySeconds_ - linearSolveSeconds_ - outputSeconds_;
  std::printf(
      "  wall time %.3f s: meshing %.3f, assembly %.3f, linear solve %.3f, output %.3f, "
      "other %.3f\n",
      total, meshingSeconds_, assemblySeconds_, linearSolveSeconds_, outputSeconds_, other);
  // The linear solve's split, from the solvers' own clocks (LinearSolver.hpp): which of
  // the three grows with the size is what decides between a better factorization and fewer
  // of them (benchmarks/scaling).
  const LinearSolverTimes linear = linearSolverTimes();
  std::printf(
      "  linear solve split %.3f s: analysis %.3f (%ld), factorization %.3f (%ld), solves "
      "%.3f (%ld); systems up to %ld unknowns, %ld of the analyses with mumps\n",
      linear.analysisSeconds + linear.factorizationSeconds + linear.solveSeconds,
      linear.analysisSeconds, linear.analyses, linear.factorizationSeconds, linear.factorizations,
      linear.solveSeconds, linear.solves, linear.largestSystem, linear.mumpsAnalyses);
  std::printf(
      "  time folders written on a second thread in %.3f s (output above: what the steps "
      "waited for them)\n",
      writingSeconds);
  printMemory(state.nodes.size());
}

// The peak resident memory is a high-water mark (the largest factorization, the heap's
// fragments); the heap in use at the end is what the run still holds: a leak would make it
// grow with the steps at the same node count (benchmarks/scaling, "Memory").
void RunStatistics::printMemory(std::size_t nodes) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peakMiB = double(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  const double perNode = nodes > 0 ? double(usage.ru_maxrss) / double(nodes) : 0.0;
#if defined(__GLIBC__)
  const struct mallinfo2 heap = mallinfo2();
  const double inUseMiB = double(heap.uordblks + heap.hblkhd) / (1024.0 * 1024.0);
  std::printf(
      "  memory              peak resident %.1f MiB (%.1f KiB per node at the end), heap in "
      "use at the end %.1f MiB (%.1f KiB per node)\n",
      peakMiB, perNode, inUseMiB, nodes > 0 ? inUseMiB * 1024.0 / double(nodes) : 0.0);
#else
  std::printf("  memory              peak resident %.1f MiB (%.1f KiB per node at the end)\n",
              peakMiB, perNode);
#endif
}

}  // namespace pfem
