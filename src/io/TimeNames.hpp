#pragma once
// Time folder names as OpenFOAM writes them ("0", "0.05", "1e-05") and the list of the
// time folders of a case in numerical order.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pfem {

// OpenFOAM's general format: at most `precision` significant digits, no trailing zeros,
// scientific notation when the exponent is < -4 or >= precision. timeName(0) == "0".
std::string timeName(double time, int precision = 6);

// The value of a folder name if it is a time name (a number and nothing else).
std::optional<double> parseTimeName(const std::string& name);

struct TimeFolder {
  double value;
  std::string name;
  std::filesystem::path path;
};

// Time folders directly under caseDir, sorted by value (not by name). Only folders whose
// name parses as a number count; hidden (.tmp) folders are never listed.
std::vector<TimeFolder> listTimeFolders(const std::filesystem::path& caseDir);

}  // namespace pfem
