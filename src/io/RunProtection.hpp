#pragma once
// A run never overwrites or deletes results it did not make unless asked: before the
// first step, time folders later than the start time and postProcessing/*/<startTime>
// folders are refused (InputError listing them), or removed with -overwrite.
#include <filesystem>
#include <string>

namespace pfem {

void protectLaterResults(const std::filesystem::path& caseDir, double startTime,
                         const std::string& startTimeName, bool overwrite);

}  // namespace pfem
