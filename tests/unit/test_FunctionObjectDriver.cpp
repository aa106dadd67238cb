// Function objects over written time folders: which folders -time and -latestTime select,
// and the same functions the solver runs, run on them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/InputError.hpp"
#include "io/CaseFiles.hpp"
#include "io/TimeSelection.hpp"
#include "post/FunctionObjectDriver.hpp"
#include "support/LatticeTank.hpp"

using namespace pfem;
namespace fs = std::filesystem;

namespace {
std::vector<TimeFolder> folders(const std::vector<double>& times) {
  std::vector<TimeFolder> result;
  for (double t : times) result.push_back({t, timeName(t), fs::path(timeName(t))});
  return result;
}

std::vector<std::string> names(const std::vector<TimeFolder>& selected) {
  std::vector<std::string> result;
  for (const TimeFolder& f : selected) result.push_back(f.name);
  return result;
}
}  // namespace

TEST(TimeSelection, AllTimesTheLatestOrAListOfTimesAndRanges) {
  const auto all = folders({0, 0.1, 0.2, 0.3, 0.5});
  EXPECT_EQ(names(TimeSelection().select(all)).size(), 5u);
  EXPECT_EQ(names(TimeSelection("", true).select(all)), (std::vector<std::string>{"0.5"}));
  EXPECT_EQ(names(TimeSelection("0.2").select(all)), (std::vector<std::string>{"0.2"}));
  EXPECT_EQ(names(TimeSelection("0,0.1:0.3").select(all)),
            (std::vector<std::string>{"0", "0.1", "0.2", "0.3"}));
  EXPECT_EQ(names(TimeSelection(":0.1,0.3:").select(all)),
            (std::vector<std::string>{"0", "0.1", "0.3", "0.5"}));
  // A bound matches a folder up to the round-off of its name (0.1 + 0.2 is not 0.3).
  EXPECT_EQ(names(TimeSelection("0.30000000000000004").select(all)),
            (std::vector<std::string>{"0.3"}));
  EXPECT_THROW(TimeSelection("0.4").select(all), InputError);
  EXPECT_THROW(TimeSelection().select(folders({})), InputError);
  EXPECT_THROW(TimeSelection("0.1:x"), InputError);
  EXPECT_THROW(TimeSelection("0.1,,0.2"), InputError);
}

TEST(FunctionObjectDriver, RunsTheCaseFunctionsOnEachSelectedFolder) {
  const fs::path caseDir =
      fs::temp_directory_path() / ("pfemFunctionDriver-" + std::to_string(getpid()));
  fs::remove_all(caseDir);
  fs::create_directories(caseDir);
  // Three folders of a water block moved up by 0, 1 and 2 cm.
  CaseState state = makeLatticeTank(LatticeTankOptions{});
  for (int k = 0; k < 3; ++k) {
    state.time = 0.1 * k;
    writeTimeFolder(caseDir, timeName(state.time), state, false);
    for (std::size_t n = 0; n < state.nodes.size(); ++n)
      if (!state.nodes.isWall(n)) state.nodes.x[n].y() += 0.01;
  }
  const Dictionary functions =
      Dictionary::fromString("centre { type centreOfMass; material water; }", "controlDict");
  const auto times = TimeSelection("0.1:").select(caseDir);
  ASSERT_EQ(times.size(), 2u);
  runFunctionsOverTimes(caseDir, &functions, times, false);

  // Written where a run started from 0.1 would write it, one row per folder.
  std::ifstream in(caseDir / "postProcessing" / "centre" / "0.1" / "centreOfMass.dat");
  ASSERT_TRUE(in) << "no centreOfMass.dat";
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> row;
    for (double v; s >> v;) row.push_back(v);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0][0], 0.1);
  EXPECT_DOUBLE_EQ(rows[1][0], 0.2);
  // The centroid is that of the meshed water (wall nodes fixed, so the triangles next to
  // the walls stretch): it rises between the folders, by less than the particles did.
  const double rise = rows[1].back() - rows[0].back();
  EXPECT_GT(rise, 0.0);
  EXPECT_LT(rise, 0.01 + 1e-12);

  // A second run refuses to replace those results unless asked.
  EXPECT_THROW(runFunctionsOverTimes(caseDir, &functions, times, false), InputError);
  EXPECT_NO_THROW(runFunctionsOverTimes(caseDir, &functions, times, true));
  fs::remove_all(caseDir);
}
