#include "io/TimeSelection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/InputError.hpp"

namespace pfem {

namespace {

double timeValue(const std::string& word, const std::string& list) {
  if (const auto value = parseTimeName(word)) return *value;
  throw InputError("-time '" + list + "': '" + word +
                   "' is not a time; expected times and ranges such as 0,0.1:0.3,0.5:");
}

// A time matches a bound when it is equal up to round-off of the folder's name.
bool atOrAfter(double time, double bound) {
  return time >= bound - 1e-9 * std::max(1.0, std::abs(bound));
}

}  // namespace

void TimeSelection::addOptions(Arguments& args) {
  args.addOption("time", "LIST", "times and ranges to process, e.g. 0.1 or '0,0.1:0.3,0.5:'");
  args.addFlag("latestTime", "process the last time folder only");
}

TimeSelection TimeSelection::read(const Arguments& args) {
  if (args.has("time") && args.flag("latestTime"))
    throw InputError("give -time or -latestTime, not both");
  return TimeSelection(args.option("time"), args.flag("latestTime"));
}

TimeSelection::TimeSelection(const std::string& times, bool latestTime)
    : text_(times), latestTime_(latestTime) {
  if (times.empty()) return;
  std::istringstream list(times);
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.empty()) throw InputError("-time '" + times + "': an empty entry");
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      const double t = timeValue(item, times);
      ranges_.push_back({t, t});
      continue;
    }
    const std::string low = item.substr(0, colon), high = item.substr(colon + 1);
    ranges_.push_back(
        {low.empty() ? -std::numeric_limits<double>::infinity() : timeValue(low, times),
         high.empty() ? std::numeric_limits<double>::infinity() : timeValue(high, times)});
  }
}

std::vector<TimeFolder> TimeSelection::select(const std::vector<TimeFolder>& folders) const {
  std::vector<TimeFolder> selected;
  if (latestTime_) {
    if (!folders.empty()) selected.push_back(folders.back());
  } else {
    for (const TimeFolder& folder : folders) {
      const bool chosen =
          ranges_.empty() || std::any_of(ranges_.begin(), ranges_.end(), [&](const Range& r) {
            return atOrAfter(folder.value, r.low) && atOrAfter(r.high, folder.value);
          });
      if (chosen) selected.push_back(folder);
    }
  }
  if (selected.empty())
    // Say which times there are, so that the range can be put right.
    throw InputError(folders.empty()
                         ? std::string("no time folders in the case")
                         : "-time '" + text_ + "' selects none of the " +
                               std::to_string(folders.size()) +
                               " time folders; expected a time or range (-time 0.1:0.5) within "
                               "the case's times, " +
                               folders.front().name + " to " + folders.back().name);
  return selected;
}

std::vector<TimeFolder> TimeSelection::select(const std::filesystem::path& caseDir) const {
  return select(listTimeFolders(caseDir));
}

}  // namespace pfem
