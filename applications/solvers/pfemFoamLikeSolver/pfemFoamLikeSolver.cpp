// pfemFoamLikeSolver: transient Lagrangian PFEM solver for free-surface flows of water and
// landslide materials (doc/theory.md). Each step:
//   remesh if due -> solve (u, p) at n+1 -> move particles -> audit volume -> functions -> write.
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/InputError.hpp"
#include "core/Stopwatch.hpp"
#include "fem/BodyForce.hpp"
#include "fem/WallConditions.hpp"
#include "io/Arguments.hpp"
#include "io/CaseFiles.hpp"
#include "io/Dictionary.hpp"
#include "io/Gravity.hpp"
#include "io/RunProtection.hpp"
#include "io/Time.hpp"
#include "io/TimeFolderWriter.hpp"
#include "io/TimeNames.hpp"
#include "materials/TransportProperties.hpp"
#include "mesh/MaterialAreas.hpp"
#include "mesh/Remesher.hpp"
#include "post/FunctionObject.hpp"
#include "post/RunStatistics.hpp"
#include "post/VolumeAudit.hpp"
#include "solve/AdaptiveStep.hpp"
#include "solve/LinearSolver.hpp"
#include "solve/ParticleMotion.hpp"
#include "solve/PfemSolutionControls.hpp"
#include "solve/PfemStepSolver.hpp"
#include "solve/PhysicalScales.hpp"
#include "solve/TimeStepControl.hpp"
#include "solve/VolumeCorrection.hpp"

namespace fs = std::filesystem;
using namespace pfem;

namespace {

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

// constant/wallConditions when the case has one; otherwise every wall is noSlip. The
// walls of `state` (they never move) give the slip walls their normals and segments.
fem::WallConditions readWallConditions(const fs::path& caseDir, const CaseState& state) {
  const fs::path file = caseDir / "constant" / "wallConditions";
  if (!fs::exists(file)) return fem::WallConditions(state.nodes.patchNames);
  const Dictionary dict = Dictionary::fromFile(file);
  return fem::WallConditions::read(&dict, state);
}

// The time folders and the post-processing files: each write saves the restart state of
// the objects that have one (so that a run restarted from the folder continues as the
// straight run does) and flushes the audit and the functions.
class SolverOutput {
 public:
  SolverOutput(const fs::path& caseDir, int timePrecision, const Remesher& remesher,
               const TimeStepControl& timeStep, const VolumeAudit& audit,
               const FunctionObjectList& functions)
      : writer_(caseDir),
        timePrecision_(timePrecision),
        remesher_(remesher),
        timeStep_(timeStep),
        audit_(audit),
        functions_(functions) {}

  // Starts writing the folder of state.time (on a second thread, see io/TimeFolderWriter.hpp);
  // returns the seconds the caller waited.
  double write(CaseState& state) {
    Stopwatch clock;
    remesher_.save(state);
    timeStep_.save(state);
    audit_.save(state);
    writer_.write(timeName(state.time, timePrecision_), state, true);
    audit_.flush();
    functions_.flush();
    return clock.seconds();
  }
  // Waits until the last folder is complete, and reports any write error; returns the wait.
  double finish() {
    Stopwatch clock;
    writer_.finish();
    return clock.seconds();
  }
  double writingSeconds() const { return writer_.writingSeconds(); }

 private:
  TimeFolderWriter writer_;
  int timePrecision_;
  const Remesher& remesher_;
  const TimeStepControl& timeStep_;
  const VolumeAudit& audit_;
  const FunctionObjectList& functions_;
};

}  // namespace

int main(int argc, char** argv) {
  return runApplication("pfemFoamLikeSolver", [&] {
    Arguments args("pfemFoamLikeSolver",
                   "Transient PFEM solver for free-surface flows of water and landslides");
    args.addFlag("overwrite", "replace results later than the start time (otherwise refused)");
    args.parse(argc, argv);
    const fs::path caseDir = args.caseDir();
    const Stopwatch wall;

    // Read the case: every dictionary is checked before anything is written.
    const Dictionary controlDict = Dictionary::fromFile(caseDir / "system" / "controlDict");
    const ControlDict control = ControlDict::read(controlDict);
    const Dictionary pfemSolution = Dictionary::fromFile(caseDir / "system" / "pfemSolution");
    const PfemSolutionControls controls = PfemSolutionControls::read(pfemSolution);
    const StepSettings stepSettings = StepSettings::read(pfemSolution);
    const TransportProperties transport = TransportProperties::read(
        Dictionary::fromFile(caseDir / "constant" / "transportProperties"));
    const BodyForce bodyForce = BodyForce::read(caseDir);
    checkCaseWritable(caseDir);  // a read-only case fails here, not at the first write
    // A killed run's leftovers go first, so that the start folder is chosen among whole ones.
    for (const std::string& line : cleanLeftoversOfKilledRuns(caseDir))
      std::printf("pfemFoamLikeSolver: %s\n", line.c_str());
    const fs::path startFolder = startTimeFolder(caseDir, control);
    CaseState state = readTimeFolder(startFolder);
    checkMaterials(state, transport, startFolder);
    const fem::WallConditions walls = readWallConditions(caseDir, state);
    const std::string startName = startFolder.filename().string();
    const std::int64_t startIndex = state.timeIndex;
    if (!control.running(state.time))
      throw InputError("the start time " + startName + " is not before endTime " +
                       timeName(control.endTime, control.timePrecision));
    for (const std::string& line :
         protectLaterResults(caseDir, state.time, startName, args.flag("overwrite"),
                             control.startFrom == StartFrom::latestTime))
      std::printf("pfemFoamLikeSolver: %s\n", line.c_str());

    // The objects of the loop; those with restart state take it from the start folder.
    PfemStepSolver stepSolver(stepSettings, transport, walls);
    stepSolver.setPressureSolved(state.timeIndex > 0);  // a folder the solver wrote
    Remesher remesher(controls.remeshing, upwards(bodyForce.gravity()));
    remesher.restore(state);
    ParticleMotion motion(state, controls.wallClearance, controls.domain);
    WriteSchedule writes(control, state.time, state.timeIndex);
    TimeStepControl timeStep(control, controls.timeStepping);
    checkPhysicalScales(caseDir, state, transport, bodyForce, control, controls.timeStepping);
    timeStep.restore(state);
    // Each material's meshed area now: kept current by the remeshes and after each step.
    std::vector<double> volumes = materialAreas(state.nodes, state.triangles);
    VolumeAudit audit(postProcessingFile(caseDir, "volume", startName, "volume.dat"),
                      state.nodes.materialNames, volumes);
    audit.restore(state);
    FunctionObjectList functions(control.functions,
                                 FunctionContext{caseDir, startName, state.nodes.materialNames,
                                                 state.nodes.patchNames, caseExtent(state.nodes)});
    VolumeCorrection volumeCorrection(controls.volumeCorrection, audit.initial());
    volumeCorrection.setReference(audit.reference());  // less what left before a restart
    AdaptiveStep step(stepSolver, timeStep, volumeCorrection, remesher, bodyForce);
    SolverOutput output(caseDir, control.timePrecision, remesher, timeStep, audit, functions);
    RunStatistics statistics(state.nodes.materialNames.size(), state.time, wall);

    std::printf("pfemFoamLikeSolver: case %s, start %s, end %s, %zu nodes\n",
                fs::absolute(caseDir).lexically_normal().c_str(), startName.c_str(),
                timeName(control.endTime, control.timePrecision).c_str(), state.nodes.size());
    const LinearSolverChoice& linear = stepSolver.linearSolverChoice();
    std::printf("pfemFoamLikeSolver: linear solver %s: %s\n",
                linearSolverDescription(linear).c_str(), linear.reason.c_str());

    while (control.running(state.time)) {
      std::string remeshReason;
      if (remesher.due()) {
        remeshReason = remesher.reason();
        statistics.remeshed(remesher.remesh(state, volumes));
      }
      const StepOutcome solved = step.solve(state, volumes, writes, remeshReason);
      if (!solved.converged) {
        // The last good state goes into its own folder, never over the start folder: when no
        // step was taken since the start, there is nothing new to keep.
        const bool stepsTaken = state.timeIndex > startIndex;
        timeStep.abandonStep();
        if (stepsTaken) output.write(state);
        output.finish();
        char minimum[32];
        std::snprintf(minimum, sizeof minimum, "%g", timeStep.minDeltaT());
        throw InputError(std::string("time step below minDeltaT ") + minimum +
                         " at t = " + timeName(state.time, 10) +
                         (stepsTaken ? "; the last good state is written in " +
                                           timeName(state.time, control.timePrecision) + "/"
                                     : "; no step was taken, and the start folder " + startName +
                                           "/ is left as it was") +
                         " (lower maxCo or check the material parameters and gravity)");
      }
      const MotionReport moved = motion.move(state, solved.dt);
      if (!moved.removedVolume.empty()) {  // what left is not to be replaced
        audit.removed(moved.removedVolume);
        volumeCorrection.setReference(audit.reference());
      }
      state.time = timeStep.stepEnd(state.time);
      ++state.timeIndex;
      statistics.stepTaken(solved, moved);

      volumes = materialAreas(state.nodes, state.triangles);
      audit.record(state.time, volumes);
      const std::string functionProgress = functions.execute(state);
      remesher.stepEnded(state);
      // The heap's free pages back to the system now and then: the linear solvers keep what
      // a remesh frees for the next mesh, and over thousands of steps the fragments would
      // pile up (benchmarks/scaling/README.md, "Memory against the length of a run").
      if (state.timeIndex % 100 == 0) returnFreedMemory();
      const bool written =
          writes.stepEnded(state.time, state.timeIndex) || !control.running(state.time);
      if (written) {
        statistics.addOutputSeconds(output.write(state));
        // The step solver starts afresh, as it does in a run restarted from this folder (no
        // extrapolated guess, a new factorization): both then continue alike.
        stepSolver.startAfresh();
      }
      statistics.printProgress(state, control.endTime, solved, audit.currentDrift(),
                               functionProgress, written);
    }

    statistics.addOutputSeconds(output.finish());
    statistics.printSummary(state, control.timePrecision, audit, volumeCorrection,
                            output.writingSeconds());
    if (functions.size() > 0)
      std::printf("  function objects %.3f s (%.2f%% of the wall time, within `other`): %s\n",
                  functions.seconds(), 100.0 * functions.seconds() / wall.seconds(),
                  functions.timing().c_str());
    return 0;
  });
}
