#pragma once
// A run never overwrites or deletes results it did not make unless asked: before the
// first step, time folders later than the start time and postProcessing/*/<startTime>
// folders are refused (InputError listing them), or removed with -overwrite.
#include <filesystem>
#include <string>
#include <vector>

namespace pfem {

void protectLaterResults(const std::filesystem::path& caseDir, double startTime,
                         const std::string& startTimeName, bool overwrite);

// What a killed run leaves: the hidden folders and files its atomic writes were making
// (`.<time>.tmp-<pid>`, `.<name>.tmp-<pid>` under postProcessing/) and a time folder it had
// moved aside to replace (`.<time>.old-<pid>`), of processes that are gone. Temporaries are
// removed; a folder moved aside goes back in place when the new one never arrived, and is
// removed when it did. Returns a line per leftover, for the log.
std::vector<std::string> cleanLeftoversOfKilledRuns(const std::filesystem::path& caseDir);

}  // namespace pfem
