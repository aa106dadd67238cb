#include "io/TimeNames.hpp"

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "core/InputError.hpp"
#include "io/DictionaryTokenizer.hpp"

namespace pfem {

std::string timeName(double time, int precision) {
  // %g is exactly std::ostream's default floatfield with setprecision(p), which is what
  // OpenFOAM's "general" timeFormat uses.
  precision = std::clamp(precision, 1, 17);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, time);
  std::string name = buffer;
  if (name == "-0") name = "0";
  return name;
}

std::optional<double> parseTimeName(const std::string& name) {
  double value = 0.0;
  if (!dictionary_detail::parseNumber(name, value)) return std::nullopt;
  return value;
}

std::vector<TimeFolder> listTimeFolders(const std::filesystem::path& caseDir) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(caseDir, error))
    throw InputError("the case folder '" + caseDir.string() + "' does not exist");
  std::vector<TimeFolder> folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(caseDir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.front() == '.') continue;  // hidden: half-written folders
    if (!entry.is_directory(error)) continue;
    if (const std::optional<double> value = parseTimeName(name))
      folders.push_back(TimeFolder{*value, name, entry.path()});
  }
  if (error)
    throw InputError("cannot list the case folder '" + caseDir.string() + "': " + error.message());
  std::sort(folders.begin(), folders.end(), [](const TimeFolder& a, const TimeFolder& b) {
    return a.value != b.value ? a.value < b.value : a.name < b.name;
  });
  return folders;
}

}  // namespace pfem
