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

// A run writes its time folders and <case>.pvd into the case folder and its functions' files
// under postProcessing/: InputError, before the first step, when it cannot create a file in
// the case folder or in postProcessing/ and the folders under it (two levels), e.g. a
// read-only folder or file system. Tried by creating a hidden file, since permission bits do
// not tell (root ignores them; a read-only mount or an immutable folder does not).
void checkCaseWritable(const std::filesystem::path& caseDir);

}  // namespace pfem
