#pragma once
// Whole-file writes that a crash can never leave half done: write a temporary beside
// the target, flush, then rename over it (rename is atomic within a file system).
#include <filesystem>
#include <string>

namespace pfem {

void writeFileAtomically(const std::filesystem::path& file, const std::string& contents);

}  // namespace pfem
