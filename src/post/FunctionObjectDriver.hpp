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

// Reads each of `times` in turn and executes `functions` (a `functions { }` dictionary;
// nullptr: none) on it, then flushes their files. InputError, before anything is written,
// when a function's output folder exists and not `overwrite`. Returns the functions' last
// progress ("  name value" each).
std::string runFunctionsOverTimes(const std::filesystem::path& caseDir, const Dictionary* functions,
                                  const std::vector<TimeFolder>& times, bool overwrite);

}  // namespace pfem
