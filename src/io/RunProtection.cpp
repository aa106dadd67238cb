#include "io/RunProtection.hpp"

#include <cmath>
#include <vector>

#include "core/InputError.hpp"
#include "io/TimeNames.hpp"

namespace pfem {

void protectLaterResults(const std::filesystem::path& caseDir, double startTime,
                         const std::string& startTimeName, bool overwrite) {
  namespace fs = std::filesystem;
  std::vector<fs::path> later;
  for (const TimeFolder& t : listTimeFolders(caseDir))
    if (t.value > startTime + 1e-12 * std::max(1.0, std::abs(startTime))) later.push_back(t.path);
  const fs::path post = caseDir / "postProcessing";
  if (fs::is_directory(post))
    for (const auto& function : fs::directory_iterator(post))
      if (fs::exists(function.path() / startTimeName))
        later.push_back(function.path() / startTimeName);
  if (later.empty()) return;
  if (!overwrite) {
    std::string list;
    for (std::size_t k = 0; k < later.size() && k < 6; ++k)
      list.append(" ").append(fs::relative(later[k], caseDir).string());
    if (later.size() > 6) list += " ... (" + std::to_string(later.size()) + " in all)";
    throw InputError("results after the start time " + startTimeName + " exist:" + list +
                     "; run with -overwrite to replace them, or set startFrom latestTime");
  }
  for (const fs::path& p : later) fs::remove_all(p);
}

}  // namespace pfem
