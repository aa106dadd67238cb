#include "post/FunctionObjectDriver.hpp"

#include "core/InputError.hpp"
#include "io/CaseFiles.hpp"

namespace pfem {

std::string runFunctionsOverTimes(const std::filesystem::path& caseDir, const Dictionary* functions,
                                  const std::vector<TimeFolder>& times, bool overwrite) {
  namespace fs = std::filesystem;
  if (times.empty()) throw InputError("no time folders to process");
  const std::string first = times.front().name;
  if (functions)
    for (const std::string& name : functions->keys()) {
      const fs::path folder = caseDir / "postProcessing" / name / first;
      if (!fs::exists(folder)) continue;
      if (!overwrite)
        throw InputError(fs::relative(folder, caseDir).string() +
                         " exists; run with -overwrite to replace it");
      fs::remove_all(folder);
    }
  CaseState state = readTimeFolder(times.front().path);
  FunctionObjectList list(functions, FunctionContext{caseDir, first, state.nodes.materialNames});
  std::string progress;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (k > 0) state = readTimeFolder(times[k].path);
    progress = list.execute(state);
  }
  list.flush();
  return progress;
}

}  // namespace pfem
