#pragma once
// Runs a case's function objects over its written time folders, with the same code the
// solver runs after each step: a post-processing utility is this and a short main
// (applications/utilities/pfemPostProcess). The functions write
// postProcessing/<name>/<first selected time>/, as a run started from that time would.
#include <filesystem>
#include <vector>

#include "io/Dictionary.hpp"
#include "io/TimeNames.hpp"
#include "post/FunctionObject.hpp"

namespace pfem {

struct FunctionsRun {
  std::string progress;  // the functions' last progress, "  name value" each
  std::string summary;   // their summaries, a line each
  std::size_t functions = 0;
};

// Reads each of `times` in turn and executes `functions` (a `functions { }` dictionary;
// nullptr: none; only the types in `onlyTypes` when it is not empty) on it, then flushes
// their files. InputError, before anything is written, when a function's output folder
// exists and not `overwrite`.
FunctionsRun runFunctionsOverTimes(const std::filesystem::path& caseDir,
                                   const Dictionary* functions,
                                   const std::vector<TimeFolder>& times, bool overwrite,
                                   const std::vector<std::string>& onlyTypes = {});

}  // namespace pfem
