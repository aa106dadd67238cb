#pragma once
// A run never overwrites or deletes results it did not make unless asked: before the
// first step, time folders later than the start time and postProcessing/*/<startTime>
// folders are refused (InputError listing them), or removed with -overwrite.
#include <filesystem>
#include <string>
#include <vector>

namespace pfem {

// Refuses (InputError) to start at startTime when time folders after it exist, or
// postProcessing/<function>/<startTimeName>/ folders of an earlier run from the same start,
// unless `overwrite`, which removes them. Continuing (startFrom latestTime) from the latest
// time folder, the postProcessing folders of that start are a run's that wrote no later
// folder (killed during its first write, say): they are replaced without -overwrite, since
// the new run rewrites every row they hold, and a line per folder says so (returned).
std::vector<std::string> protectLaterResults(const std::filesystem::path& caseDir, double startTime,
                                             const std::string& startTimeName, bool overwrite,
                                             bool continuing = false);

// What a killed run leaves: the hidden folders and files its atomic writes were making
// (`.<time>.tmp-<pid>`, `.<name>.tmp-<pid>` under postProcessing/) and a time folder it had
// moved aside to replace (`.<time>.old-<pid>`), of processes that are gone. Temporaries are
// removed; a folder moved aside goes back in place when the new one never arrived, and is
// removed when it did. Returns a line per leftover, for the log.
std::vector<std::string> cleanLeftoversOfKilledRuns(const std::filesystem::path& caseDir);

// A run writes its time folders and <case>.pvd into the case folder and its functions' files
// under postProcessing/: InputError, before the first step, when it cannot create a file in
// the case folder or in postProcessing/ and the folders under it (two levels), e.g. a
// read-only folder or file system. Tried by creating a hidden file, since permission bits do
// not tell (root ignores them; a read-only mount or an immutable folder does not).
void checkCaseWritable(const std::filesystem::path& caseDir);

}  // namespace pfem
