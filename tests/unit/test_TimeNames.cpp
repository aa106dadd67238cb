// Time folder names as OpenFOAM writes them, and the numerical (not alphabetical) order
// of the time folders of a case.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/InputError.hpp"
#include "io/RunProtection.hpp"
#include "io/TimeNames.hpp"

namespace fs = std::filesystem;
using pfem::listTimeFolders;
using pfem::parseTimeName;
using pfem::timeName;

TEST(TimeNames, GeneralFormatLikeAnOstreamWithSetprecision) {
  EXPECT_EQ(timeName(0.0), "0");
  EXPECT_EQ(timeName(-0.0), "0");
  EXPECT_EQ(timeName(0.05), "0.05");
  EXPECT_EQ(timeName(1e-05), "1e-05");
  EXPECT_EQ(timeName(0.0001), "0.0001");  // exponent -4: still fixed notation
  EXPECT_EQ(timeName(2.5), "2.5");
  EXPECT_EQ(timeName(100.0), "100");
  EXPECT_EQ(timeName(123456.0), "123456");
  EXPECT_EQ(timeName(1234567.0), "1.23457e+06");  // exponent >= precision
  EXPECT_EQ(timeName(1.0 / 3.0), "0.333333");
}

TEST(TimeNames, RoundingHidesFloatingPointSums) {
  EXPECT_NE(0.1 + 0.2, 0.3);
  EXPECT_EQ(timeName(0.1 + 0.2, 6), "0.3");
  EXPECT_EQ(timeName(0.1 + 0.2, 10), "0.3");
  EXPECT_EQ(timeName(0.1 + 0.2, 17), "0.30000000000000004");
  // Accumulated steps: 0.01 added 30 times is not exactly 0.3 but is named so.
  double time = 0.0;
  for (int step = 0; step < 30; ++step) time += 0.01;
  EXPECT_EQ(timeName(time), "0.3");
}

TEST(TimeNames, PrecisionLimitsTheSignificantDigits) {
  EXPECT_EQ(timeName(0.12345, 3), "0.123");
  EXPECT_EQ(timeName(0.0012345, 2), "0.0012");
  EXPECT_EQ(timeName(12.5, 2), "12");  // round half to even, as printf does
  EXPECT_EQ(timeName(1.5, 1), "2");
}

TEST(TimeNames, NamesReadBackWithinTheirPrecision) {
  for (int k = 1; k <= 2000; k += 7) {
    const double time = k * 1.7e-3;
    const std::optional<double> back = parseTimeName(timeName(time));
    ASSERT_TRUE(back.has_value()) << timeName(time);
    // Six significant digits: the relative rounding error is at most 5e-6.
    EXPECT_LE(std::abs(*back - time), 5e-6 * time) << timeName(time);
  }
}

TEST(TimeNames, ParseAcceptsOnlyNumbers) {
  EXPECT_EQ(parseTimeName("0"), 0.0);
  EXPECT_EQ(parseTimeName("0.5"), 0.5);
  EXPECT_EQ(parseTimeName("1e-05"), 1e-05);
  EXPECT_EQ(parseTimeName("1.23457e+06"), 1.23457e+06);
  for (const char* name : {"", "constant", "system", "0.5x", "1.2.3", "1e", "inf", "nan", ".5.tmp",
                           "0x10", " 1", "1 ", "-", "0_orig"})
    EXPECT_FALSE(parseTimeName(name).has_value()) << "'" << name << "'";
}

namespace {
class TempCase {
 public:
  TempCase() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("pfem_test_TimeNames_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempCase() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};
}  // namespace

TEST(TimeNames, TimeFoldersAreSortedByValueNotByName) {
  TempCase tempCase;
  for (const char* folder :
       {"1", "0.5", "1e-05", "0", "10", "2", "constant", "system", ".tmp_0.7", "0.25.orig"})
    fs::create_directories(tempCase.path() / folder);
  std::ofstream(tempCase.path() / "3") << "a file, not a folder\n";
  const std::vector<pfem::TimeFolder> folders = listTimeFolders(tempCase.path());
  std::vector<std::string> names;
  for (const auto& folder : folders) names.push_back(folder.name);
  EXPECT_EQ(names, (std::vector<std::string>{"0", "1e-05", "0.5", "1", "2", "10"}));
  ASSERT_EQ(folders.size(), 6u);
  EXPECT_EQ(folders[1].value, 1e-05);
  EXPECT_EQ(folders[5].value, 10.0);
  EXPECT_EQ(folders[2].path, tempCase.path() / "0.5");
}

TEST(TimeNames, EmptyCaseHasNoTimeFoldersAndMissingCaseIsAnError) {
  TempCase tempCase;
  EXPECT_TRUE(listTimeFolders(tempCase.path()).empty());
  EXPECT_THROW(listTimeFolders(tempCase.path() / "missing"), pfem::InputError);
}

// A failed run writes its last good state under the time's name at timePrecision, which may
// round up (0.961178 for 0.9611776981): a restart from that folder must not count the folder
// itself as a result after its start (it was refused, "results after the start time
// 0.961178 exist: 0.961178"), while a truly later folder still is.
TEST(TimeNames, TheStartFolderIsNotLaterThanItsOwnTimeWhenItsNameRoundsUp) {
  TempCase tempCase;
  fs::create_directories(tempCase.path() / "0.961178");
  EXPECT_NO_THROW(
      pfem::protectLaterResults(tempCase.path(), 0.9611776981, "0.961178", false, true));
  fs::create_directories(tempCase.path() / "0.97");
  EXPECT_THROW(pfem::protectLaterResults(tempCase.path(), 0.9611776981, "0.961178", false, true),
               pfem::InputError);
}
