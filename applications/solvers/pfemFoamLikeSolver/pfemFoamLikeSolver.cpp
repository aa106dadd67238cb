// pfemFoamLikeSolver: transient Lagrangian PFEM solver for free-surface flows of water and
// landslide materials (DESIGN.md section 5). Each step:
//   remesh if needed -> solve (u, p) at n+1 -> move particles -> audit volume -> write.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/InputError.hpp"
#include "core/Stopwatch.hpp"
#include "io/Arguments.hpp"
#include "io/CaseFiles.hpp"
#include "io/Dictionary.hpp"
#include "io/Gravity.hpp"
#include "io/Time.hpp"
#include "io/TimeFolderWriter.hpp"
#include "io/TimeNames.hpp"
#include "materials/TransportProperties.hpp"
#include "mesh/AlphaShapeMesher.hpp"
#include "mesh/ParticleSpacing.hpp"
#include "mesh/RemeshCriterion.hpp"
#include "post/FunctionObject.hpp"
#include "post/VolumeAudit.hpp"
#include "solve/ParticleMotion.hpp"
#include "solve/PfemSolutionControls.hpp"
#include "solve/PfemStepSolver.hpp"
#include "solve/RunProtection.hpp"
#include "solve/TimeStepControl.hpp"
#include "solve/VolumeCorrection.hpp"

namespace fs = std::filesystem;
using namespace pfem;

namespace {

struct TimeSplit {
  double meshing = 0, assembly = 0, linearSolve = 0, output = 0;
};

// V0 of each material: kept in the time folders so a restart measures drift from the
// case's first time, not from where it restarted.
std::vector<double> initialVolumes(const CaseState& state) {
  std::vector<double> current = materialAreas(state.nodes, state.triangles);
  for (std::size_t m = 0; m < current.size(); ++m) {
    auto it = state.solverState.find("initialVolume." + state.nodes.materialNames[m]);
    if (it != state.solverState.end()) current[m] = it->second;
  }
  return current;
}

void checkMaterials(const CaseState& state, const TransportProperties& transport,
                    const fs::path& folder) {
  if (state.nodes.materialNames != transport.names()) {
    std::string inFolder, inDict;
    for (const auto& n : state.nodes.materialNames) inFolder += " " + n;
    for (const auto& n : transport.names()) inDict += " " + n;
    throw InputError("the phases of " + folder.string() + " (" + inFolder +
                     " ) differ from constant/transportProperties (" + inDict +
                     " ); re-run blockPfemMesh");
  }
}

}  // namespace

int main(int argc, char** argv) {
  return runApplication("pfemFoamLikeSolver", [&] {
    Arguments args("pfemFoamLikeSolver",
                   "Transient PFEM solver for free-surface flows of water and landslides");
    args.addFlag("overwrite", "replace results later than the start time (otherwise refused)");
    args.parse(argc, argv);
    const fs::path caseDir = args.caseDir();
    Stopwatch wall;

    // Read the case: every dictionary is checked before anything is written.
    const Dictionary controlDict = Dictionary::fromFile(caseDir / "system" / "controlDict");
    const ControlDict control = ControlDict::read(controlDict);
    const Dictionary pfemSolution = Dictionary::fromFile(caseDir / "system" / "pfemSolution");
    const PfemSolutionControls controls = PfemSolutionControls::read(pfemSolution);
    const StepSettings stepSettings = StepSettings::read(pfemSolution);
    const TransportProperties transport = TransportProperties::read(
        Dictionary::fromFile(caseDir / "constant" / "transportProperties"));
    const Vector gravity = readGravity(Dictionary::fromFile(caseDir / "constant" / "g"));
    const fs::path startFolder = startTimeFolder(caseDir, control);
    CaseState state = readTimeFolder(startFolder);
    checkMaterials(state, transport, startFolder);
    const std::string startName = startFolder.filename().string();
    const double startTime = state.time;
    if (state.time >= control.endTime * (1 - 1e-12))
      throw InputError("the start time " + startName + " is not before endTime " +
                       timeName(control.endTime, control.timePrecision));
    const FunctionContext context{caseDir, startName, state.nodes.materialNames};
    protectLaterResults(caseDir, state.time, startName, args.flag("overwrite"));

    PfemStepSolver stepSolver(stepSettings, transport);
    AlphaShapeMesher mesher(controls.remeshing.alpha, upwards(gravity));
    RemeshCriterion remeshCriterion(controls.remeshing);
    ParticleMotion motion(state, controls.wallClearance, controls.domain);
    WriteSchedule writes(control, state.time, state.timeIndex);
    TimeStepControl timeStep(control, controls.timeStepping,
                             state.solverState.count("deltaT") ? state.solverState["deltaT"] : 0);
    VolumeAudit audit(postProcessingFile(caseDir, "volume", startName, "volume.dat"),
                      state.nodes.materialNames, initialVolumes(state));
    auto functions = makeFunctionObjects(control.functions, context);
    VolumeCorrection volumeCorrection(controls.volumeCorrection, audit.initial());

    // A folder this solver wrote holds its mesh and where the remeshing criterion stood, so
    // that a restart goes on from them as the straight run did. The first step remeshes
    // when the folder holds neither (blockPfemMesh's 0/), when alpha changed since, or when
    // a remesh was due.
    bool remeshNow = true;
    std::string nextRemeshReason = "start";
    if (!state.meshedPositions.empty() && state.solverState.count("remeshPending") &&
        state.solverState["remeshPending"] == 0 && state.solverState.count("meshAlpha") &&
        state.solverState["meshAlpha"] == controls.remeshing.alpha &&
        state.solverState.count("stepsSinceRemesh")) {
      remeshCriterion.restore(state.triangles, state.meshedPositions,
                              static_cast<int>(state.solverState["stepsSinceRemesh"]));
      remeshNow = false;
    }

    TimeFolderWriter writer(caseDir);  // on a second thread; see io/TimeFolderWriter.hpp
    auto writeNow = [&](TimeSplit& split) {
      Stopwatch clock;
      const bool meshCurrent = remeshCriterion.meshedPositions().size() == state.nodes.size();
      state.meshedPositions =
          meshCurrent ? remeshCriterion.meshedPositions() : std::vector<Vector>{};
      state.solverState["remeshPending"] = remeshNow || !meshCurrent ? 1 : 0;
      state.solverState["stepsSinceRemesh"] = remeshCriterion.stepsSinceRemesh();
      state.solverState["meshAlpha"] = controls.remeshing.alpha;
      state.solverState["deltaT"] = timeStep.unclipped();
      for (std::size_t m = 0; m < audit.names().size(); ++m)
        state.solverState["initialVolume." + audit.names()[m]] = audit.initial()[m];
      writer.write(timeName(state.time, control.timePrecision), state, true);
      audit.flush();
      for (const auto& f : functions) f->flush();
      split.output += clock.seconds();
    };

    std::printf("pfemFoamLikeSolver: case %s, start %s, end %s, %zu nodes\n",
                fs::absolute(caseDir).lexically_normal().c_str(), startName.c_str(),
                timeName(control.endTime, control.timePrecision).c_str(), state.nodes.size());

    TimeSplit split;
    std::vector<double> remeshVolumeChange(state.nodes.materialNames.size(), 0.0);
    long steps = 0, remeshes = 0, iterations = 0, retries = 0, factorizations = 0;
    std::size_t removed = 0, removedAtWalls = 0, wallCorrections = 0, merged = 0, inserted = 0;
    bool connectivityChanged = true;
    // Each material's meshed area now: kept up to date by the remesh and after each step,
    // so that the volume correction, the audit and the remeshing share reuse one sum.
    std::vector<double> volumes = materialAreas(state.nodes, state.triangles);
    // Merge close particles, triangulate, add particles on long edges (into the same
    // triangulation).
    auto remesh = [&] {
      Stopwatch clock;
      const std::vector<double> before = volumes;
      const SpacingReport spacing =
          mergeCloseParticles(state, controls.remeshing.minParticleDistance);
      merged += spacing.merged;
      removedAtWalls += spacing.removedAtWalls;
      reorderNodes(state, spatialOrder(state.nodes.x));
      mesher.mesh(state.nodes, state.triangles);
      const std::size_t meshedNodes = state.nodes.size();
      if (const std::size_t added =
              insertParticlesOnLongEdges(state, controls.remeshing.maxEdgeLength)) {
        inserted += added;
        mesher.addNodes(state.nodes, meshedNodes, state.triangles);
        reorderNodes(state, spatialOrder(state.nodes.x));  // the added nodes among the others
      }
      remeshCriterion.meshChanged(state.nodes, state.triangles);
      volumes = materialAreas(state.nodes, state.triangles);
      // What remeshing itself adds or removes, apart from what the steps do.
      if (steps > 0)
        for (std::size_t m = 0; m < volumes.size(); ++m)
          remeshVolumeChange[m] += volumes[m] - before[m];
      split.meshing += clock.seconds();
      connectivityChanged = true;
      ++remeshes;
    };

    while (state.time < control.endTime * (1 - 1e-12)) {
      std::string remeshReason = remeshNow ? nextRemeshReason : "";
      if (remeshNow) remesh();
      double dt = timeStep.propose(state.nodes, state.time, writes);
      const double courantStep = timeStep.unclipped();
      StepReport report;
      for (;;) {
        stepSolver.setDilationRates(volumeCorrection.dilationRates(volumes, courantStep));
        report = stepSolver.solve(state.nodes, state.triangles, dt, gravity, connectivityChanged);
        split.assembly += report.assemblySeconds;
        split.linearSolve += report.linearSolveSeconds;
        iterations += report.iterations;
        factorizations += report.factorizations;
        if (report.converged) break;
        ++retries;
        std::printf("  step at t = %.6g with dt = %.3g failed (%s): retrying with dt/2\n",
                    state.time, dt, report.failure.c_str());
        if (!timeStep.halve()) {
          writeNow(split);
          writer.finish();
          throw InputError("time step below minDeltaT " + std::to_string(timeStep.minDeltaT()) +
                           " at t = " + timeName(state.time, 10) +
                           "; the last good state is written in " +
                           timeName(state.time, control.timePrecision) +
                           "/ (lower maxCo or check the material parameters)");
        }
        dt = timeStep.current();
        connectivityChanged = true;  // the failed attempt may have left a partial factorization
        // A sliver that inverts at any dt is cured by a new triangulation, not by a shorter
        // step: remesh once per step before halving further.
        if (remeshReason.empty()) {
          remeshReason = "failure";
          remesh();
        }
      }
      connectivityChanged = false;
      volumeCorrection.stepAccepted(dt);
      const double courant = courantNumber(state.nodes, dt);
      const MotionReport moved = motion.move(state, dt);
      removed += moved.removed;
      wallCorrections += moved.wallCorrections;
      state.time = timeStep.landingTime() >= 0 ? timeStep.landingTime() : state.time + dt;
      ++state.timeIndex;
      ++steps;

      volumes = materialAreas(state.nodes, state.triangles);
      audit.record(state.time, volumes);
      std::string functionProgress;
      for (const auto& f : functions) {
        f->execute(state);
        const std::string p = f->progress();
        if (!p.empty()) functionProgress += "  " + p;
      }
      remeshNow = remeshCriterion.needsRemesh(state.nodes, state.triangles);
      nextRemeshReason = remeshCriterion.reason();
      const bool written = writes.stepEnded(state.time, state.timeIndex) ||
                           state.time >= control.endTime * (1 - 1e-12);
      if (written) {
        writeNow(split);
        // The step solver starts afresh, as it does in a run restarted from this folder (no
        // extrapolated guess, a new factorization): both then continue alike.
        stepSolver.startAfresh();
      }

      const double elapsed = wall.seconds();
      const double eta =
          elapsed * (control.endTime - state.time) / std::max(state.time - startTime, 1e-300);
      std::printf(
          "Time = %-10.6g step %-6ld dt %.3e  Co %.3f  iter %d  remesh %-8s dV/V0 %+.2e  "
          "wall %.2f s  ETA %.2f s%s%s\n",
          state.time, steps, dt, courant, report.iterations,
          remeshReason.empty() ? "no" : remeshReason.c_str(), audit.currentDrift(), elapsed, eta,
          functionProgress.c_str(), written ? "  [written]" : "");
    }

    {
      Stopwatch clock;
      writer.finish();  // the last folder is complete, and any write error reported, first
      split.output += clock.seconds();
    }
    const double total = wall.seconds();
    std::printf("\nEnd of run at t = %s after %ld steps (%ld step retries)\n",
                timeName(state.time, control.timePrecision).c_str(), steps, retries);
    std::printf("  remeshes            %ld (%.1f%% of steps)\n", remeshes,
                100.0 * remeshes / std::max(steps, 1L));
    std::printf("  nonlinear iterations %ld (%.2f per step), matrix factorizations %ld\n",
                iterations, double(iterations) / std::max(steps, 1L), factorizations);
    std::printf(
        "  particles removed   %zu (%zu left the domain, %zu met a wall node), merged %zu, "
        "added %zu, wall corrections %zu; %zu nodes at the end\n",
        removed + removedAtWalls, removed, removedAtWalls, merged, inserted, wallCorrections,
        state.nodes.size());
    for (std::size_t m = 0; m < audit.names().size(); ++m)
      std::printf(
          "  volume drift %-10s max %.3e  final %+.3e  (|V - V0|/V0), of which "
          "remeshing %+.3e\n",
          audit.names()[m].c_str(), audit.maxDrift(m), audit.finalDrift(m),
          audit.initial()[m] > 0 ? remeshVolumeChange[m] / audit.initial()[m] : 0.0);
    if (volumeCorrection.active())
      for (std::size_t m = 0; m < audit.names().size(); ++m)
        std::printf(
            "  volume correction %-10s asked for %+.3e of V0 over the run (the drift "
            "without it is about the sum of both)\n",
            audit.names()[m].c_str(), volumeCorrection.requested(m));
    const double other = total - split.meshing - split.assembly - split.linearSolve - split.output;
    std::printf(
        "  wall time %.3f s: meshing %.3f, assembly %.3f, linear solve %.3f, output %.3f, "
        "other %.3f\n",
        total, split.meshing, split.assembly, split.linearSolve, split.output, other);
    std::printf(
        "  time folders written on a second thread in %.3f s (output above: what the steps "
        "waited for them)\n",
        writer.writingSeconds());
    return 0;
  });
}
