#include "post/FunctionObjectDriver.hpp"

#include <algorithm>

#include "core/InputError.hpp"
#include "io/CaseFiles.hpp"

namespace pfem {

FunctionsRun runFunctionsOverTimes(const std::filesystem::path& caseDir,
                                   const Dictionary* functions,
                                   const std::vector<TimeFolder>& times, bool overwrite,
                                   const std::vector<std::string>& onlyTypes) {
  namespace fs = std::filesystem;
  if (times.empty()) throw InputError("no time folders to process");
  const std::string first = times.front().name;
  CaseState state = readTimeFolder(times.front().path);
  // Built (and so checked) before any output folder is touched.
  FunctionObjectList list(functions,
                          FunctionContext{caseDir, first, state.nodes.materialNames,
                                          state.nodes.patchNames, caseExtent(state.nodes)},
                          onlyTypes);
  if (functions)
    for (const std::string& name : functions->keys()) {
      const std::string type = functions->subDict(name).get<std::string>("type");
      if (!onlyTypes.empty() &&
          std::find(onlyTypes.begin(), onlyTypes.end(), type) == onlyTypes.end())
        continue;
      const fs::path folder = caseDir / "postProcessing" / name / first;
      if (!fs::exists(folder)) continue;
      if (!overwrite)
        throw InputError(fs::relative(folder, caseDir).string() +
                         " exists; run with -overwrite to replace it");
      fs::remove_all(folder);
    }
  FunctionsRun run;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (k > 0) state = readTimeFolder(times[k].path);
    run.progress = list.execute(state);
  }
  list.flush();
  run.summary = list.summary();
  run.functions = list.size();
  return run;
}

}  // namespace pfem
