// probeRunup: the run-up and wave-gauge functions of system/controlDict (`runup` and
// `surfaceElevation` entries of `functions { }`, post/Runup.hpp and post/SurfaceElevation.hpp)
// over written time folders, as the solver runs them each step; prints each run-up's maximum
// and its time. Writes postProcessing/<name>/<first selected time>/runup.dat, elevation.dat.
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "core/InputError.hpp"
#include "io/Arguments.hpp"
#include "io/Dictionary.hpp"
#include "io/Time.hpp"
#include "io/TimeSelection.hpp"
#include "post/FunctionObjectDriver.hpp"

namespace fs = std::filesystem;
using namespace pfem;

int main(int argc, char** argv) {
  return runApplication("probeRunup", [&] {
    Arguments args("probeRunup",
                   "Run-up and surface elevation (the controlDict's runup and surfaceElevation "
                   "functions) over written time folders");
    TimeSelection::addOptions(args);
    args.addFlag("overwrite", "replace the functions' results for the first selected time");
    args.parse(argc, argv);
    const fs::path controlFile = args.caseDir() / "system" / "controlDict";
    const Dictionary controlDict = Dictionary::fromFile(controlFile);  // control points into it
    const ControlDict control = ControlDict::read(controlDict);
    const std::vector<TimeFolder> times = TimeSelection::read(args).select(args.caseDir());
    const FunctionsRun run =
        runFunctionsOverTimes(args.caseDir(), control.functions, times, args.flag("overwrite"),
                              {"runup", "surfaceElevation"});
    if (run.functions == 0)
      throw InputError(
          controlFile.string() +
          ": no runup or surfaceElevation entry in functions { }; e.g. "
          "runup { type runup; material water; region { min (x0 y0); max (x1 y1); } }");
    std::printf("probeRunup: %zu functions over %zu time folders, %s to %s%s\n%s", run.functions,
                times.size(), times.front().name.c_str(), times.back().name.c_str(),
                run.progress.c_str(), run.summary.c_str());
    return 0;
  });
}
