#pragma once
// Which written time folders a post-processing utility runs on, as OpenFOAM's utilities
// choose them:
//   (nothing)              every time folder
//   -latestTime            the last one
//   -time 0.1              one time
//   -time '0,0.1:0.3,0.5:' a list of times and ranges (either end may be left open;
//                          ranges are inclusive)
#include <filesystem>
#include <string>
#include <vector>

#include "io/Arguments.hpp"
#include "io/TimeNames.hpp"

namespace pfem {

class TimeSelection {
 public:
  // Adds -time and -latestTime to the command line.
  static void addOptions(Arguments& args);
  // InputError for a -time list that does not parse, or with -latestTime.
  static TimeSelection read(const Arguments& args);
  // From the text of -time ("" for all times).
  explicit TimeSelection(const std::string& times = "", bool latestTime = false);

  // The selected folders among `folders` (in time order); InputError when none is.
  std::vector<TimeFolder> select(const std::vector<TimeFolder>& folders) const;
  std::vector<TimeFolder> select(const std::filesystem::path& caseDir) const;

 private:
  struct Range {
    double low, high;
  };
  std::string text_;
  bool latestTime_ = false;
  std::vector<Range> ranges_;  // empty: all times
};

}  // namespace pfem
