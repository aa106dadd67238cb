// pfemPostProcess: runs the function objects of system/controlDict (`functions { }`) over
// written time folders, as the solver runs them after each step (post/FunctionObject.hpp).
// Writes postProcessing/<name>/<first selected time>/.
#include <cstdio>

#include "io/Arguments.hpp"
#include "io/Dictionary.hpp"
#include "io/Time.hpp"
#include "io/TimeSelection.hpp"
#include "post/FunctionObjectDriver.hpp"

using namespace pfem;

int main(int argc, char** argv) {
  return runApplication("pfemPostProcess", [&] {
    Arguments args("pfemPostProcess",
                   "Runs the controlDict's function objects over written time folders");
    TimeSelection::addOptions(args);
    args.addFlag("overwrite", "replace the functions' results for the first selected time");
    args.parse(argc, argv);
    const TimeSelection selection = TimeSelection::read(args);
    const Dictionary controlDict = Dictionary::fromFile(args.caseDir() / "system" / "controlDict");
    const ControlDict control = ControlDict::read(controlDict);
    const std::vector<TimeFolder> times = selection.select(args.caseDir());
    const FunctionsRun run =
        runFunctionsOverTimes(args.caseDir(), control.functions, times, args.flag("overwrite"));
    std::printf("pfemPostProcess: %zu time folders, %s to %s%s\n%s", times.size(),
                times.front().name.c_str(), times.back().name.c_str(), run.progress.c_str(),
                run.summary.c_str());
    return 0;
  });
}
