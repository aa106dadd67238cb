// computeImpactForce: the force of the flow on walls (post/ImpactForce.hpp) over written
// time folders, with the code the solver's impactForce function runs each step:
//   computeImpactForce -patch obstacle [-patch lid]  one function per patch, no dictionary:
//                                                     postProcessing/impactForce_<patch>/
//   computeImpactForce                                the controlDict's impactForce entries
// Prints each force's largest value, its time and the last value.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/InputError.hpp"
#include "io/Arguments.hpp"
#include "io/CaseFiles.hpp"
#include "io/Dictionary.hpp"
#include "io/Time.hpp"
#include "io/TimeNames.hpp"
#include "io/TimeSelection.hpp"
#include "post/FunctionObjectDriver.hpp"

namespace fs = std::filesystem;
using namespace pfem;

int main(int argc, char** argv) {
  return runApplication("computeImpactForce", [&] {
    Arguments args("computeImpactForce",
                   "Force of the flow on walls over written time folders [N/m of width]");
    TimeSelection::addOptions(args);
    args.addRepeatableOption("patch", "name",
                             "a wall (patch) to integrate over, repeatable; without it, the "
                             "controlDict's impactForce functions");
    args.addFlag("overwrite", "replace the functions' results for the first selected time");
    args.parse(argc, argv);
    const fs::path controlFile = args.caseDir() / "system" / "controlDict";
    const std::vector<TimeFolder> all = listTimeFolders(args.caseDir());
    const std::vector<TimeFolder> times = TimeSelection::read(args).select(all);

    FunctionsRun run;
    if (const std::vector<std::string> patches = args.options("patch"); !patches.empty()) {
      std::string text;
      // The walls of the first selected folder (every folder has the same): a name that is
      // not one of them is refused here, naming the option rather than the dictionary that
      // -patch stands for.
      const std::vector<std::string> names = readTimeFolder(times.front().path).nodes.patchNames;
      for (const std::string& patch : patches) {
        for (char c : patch)
          if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
            throw InputError("-patch '" + patch +
                             "': a patch name is a word (letters, digits, _ - .)");
        if (std::find(names.begin(), names.end(), patch) == names.end()) {
          const std::string near = nearestKey(patch, names);
          throw InputError("-patch " + patch + ": no patch '" + patch + "'" +
                           (near.empty() ? "" : " (did you mean '" + near + "'?)") + " in " +
                           times.front().name + "/; the case's patches are: " + joined(names, " "));
        }
        text += "impactForce_" + patch + " { type impactForce; patches (" + patch + "); }\n";
      }
      const Dictionary functions = Dictionary::fromString(text, "-patch");
      run = runFunctionsOverTimes(args.caseDir(), &functions, times, args.flag("overwrite"));
    } else {
      const Dictionary controlDict = Dictionary::fromFile(controlFile);  // control points into it
      const ControlDict control = ControlDict::read(controlDict);
      run = runFunctionsOverTimes(args.caseDir(), control.functions, times, args.flag("overwrite"),
                                  {"impactForce"});
      if (run.functions == 0)
        throw InputError(controlFile.string() +
                         ": no impactForce entry in functions { }; give one, e.g. wallForce "
                         "{ type impactForce; patches (wall); }, or run with -patch NAME");
    }
    std::printf("computeImpactForce: %zu forces over %zu time folders, %s to %s%s\n%s",
                run.functions, times.size(), times.front().name.c_str(), times.back().name.c_str(),
                run.progress.c_str(), run.summary.c_str());
    return 0;
  });
}
