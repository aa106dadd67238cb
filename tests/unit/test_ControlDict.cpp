// system/controlDict: a good one is read back field by field; each bad input is refused
// with its key named; the start time folder is chosen as startFrom says.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "io/Time.hpp"

namespace fs = std::filesystem;
using pfem::ControlDict;
using pfem::Dictionary;
using pfem::InputError;
using testing::HasSubstr;

namespace {

const char* const goodControlDict = R"(
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
application     pfemFoamLikeSolver;
startFrom       latestTime;
startTime       0.1;
stopAt          endTime;
endTime         2.5;
deltaT          1e-3;
writeControl    adjustableRunTime;
writeInterval   0.05;
purgeWrite      0;
writeFormat     ascii;
writePrecision  8;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable yes;
adjustTimeStep  yes;
maxCo           0.4;
maxDeltaT       0.01;
functions
{
    impactForce { type forces; patches (wall); }
}
)";

// A minimal controlDict with `extra` appended (a later key replaces an earlier one).
Dictionary controlDictWith(const std::string& extra) {
  return Dictionary::fromString(
      "startTime 0;\nendTime 1;\ndeltaT 0.01;\nwriteInterval 10;\n" + extra, "controlDict");
}

InputError readError(const std::string& extra) {
  const Dictionary dict = controlDictWith(extra);
  try {
    ControlDict::read(dict);
  } catch (const InputError& error) {
    return error;
  }
  throw std::runtime_error("expected an InputError for: " + extra);
}

class TempCase {
 public:
  TempCase() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() / ("pfem_test_ControlDict_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempCase() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  // A time folder; `complete` ones hold the pfem.vtu a finished write leaves.
  void addTime(const std::string& name, bool complete) const {
    fs::create_directories(path_ / name);
    if (complete) std::ofstream(path_ / name / "pfem.vtu") << "<VTKFile/>\n";
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

ControlDict controlStartingFrom(pfem::StartFrom startFrom, double startTime) {
  ControlDict control;
  control.startFrom = startFrom;
  control.startTime = startTime;
  return control;
}

}  // namespace

TEST(ControlDict, GoodControlDictIsReadBack) {
  const Dictionary dict = Dictionary::fromString(goodControlDict, "controlDict");
  const ControlDict control = ControlDict::read(dict);
  EXPECT_EQ(control.application, "pfemFoamLikeSolver");
  EXPECT_EQ(control.startFrom, pfem::StartFrom::latestTime);
  EXPECT_EQ(control.startTime, 0.1);
  EXPECT_EQ(control.endTime, 2.5);
  EXPECT_EQ(control.deltaT, 1e-3);
  EXPECT_EQ(control.writeControl, pfem::WriteControl::adjustableRunTime);
  EXPECT_EQ(control.writeInterval, 0.05);
  EXPECT_EQ(control.timePrecision, 8);
  EXPECT_TRUE(control.adjustTimeStep);
  EXPECT_EQ(control.maxCo, 0.4);
  EXPECT_EQ(control.maxDeltaT, 0.01);
  ASSERT_NE(control.functions, nullptr);
  EXPECT_EQ(control.functions->subDict("impactForce").get<std::string>("type"), "forces");
  EXPECT_EQ(control.functions, &dict.subDict("functions"));
}

TEST(ControlDict, RunningUntilEndTimeWithinRoundOff) {
  ControlDict control;
  control.endTime = 0.2;
  EXPECT_TRUE(control.running(0.0));
  EXPECT_TRUE(control.running(0.2 * (1 - 1e-9)));
  // A step that lands on endTime up to round-off ends the run.
  EXPECT_FALSE(control.running(0.1 + 0.1 - 1e-17));
  EXPECT_FALSE(control.running(0.2));
  EXPECT_FALSE(control.running(0.3));
}

TEST(ControlDict, OptionalKeysTakeOpenFoamDefaults) {
  const ControlDict control = ControlDict::read(controlDictWith(""));
  EXPECT_EQ(control.application, "");
  EXPECT_EQ(control.startFrom, pfem::StartFrom::startTime);
  EXPECT_EQ(control.writeControl, pfem::WriteControl::timeStep);
  EXPECT_EQ(control.writeInterval, 10.0);
  EXPECT_EQ(control.timePrecision, 6);
  EXPECT_FALSE(control.adjustTimeStep);
  EXPECT_EQ(control.maxCo, 0.5);
  EXPECT_EQ(control.functions, nullptr);
  // startTime is needed only to start from it.
  const Dictionary latest = Dictionary::fromString(
      "startFrom latestTime;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n", "controlDict");
  EXPECT_EQ(ControlDict::read(latest).startTime, 0.0);
}

TEST(ControlDict, UnknownKeyIsRefusedWithTheNearestValidKey) {
  const InputError error = readError("writeIntervall 2;\n");
  EXPECT_EQ(error.keyPath(), "writeIntervall");
  EXPECT_EQ(error.where().line, 5);
  EXPECT_THAT(error.what(), HasSubstr("controlDict:5:1:"));
  EXPECT_THAT(error.what(), HasSubstr("did you mean 'writeInterval'?"));
}

TEST(ControlDict, MissingRequiredKeyIsNamed) {
  const Dictionary dict =
      Dictionary::fromString("startTime 0;\nendTim 1;\ndeltaT 0.1;\nwriteInterval 1;\n", "cd");
  try {
    ControlDict::read(dict);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    // checkKeys catches the misspelling first, pointing at it.
    EXPECT_EQ(error.keyPath(), "endTim");
    EXPECT_THAT(error.what(), HasSubstr("did you mean 'endTime'?"));
  }
  const Dictionary noDeltaT =
      Dictionary::fromString("startTime 0;\nendTime 1;\nwriteInterval 1;\n", "cd");
  EXPECT_THROW(
      {
        try {
          ControlDict::read(noDeltaT);
        } catch (const InputError& error) {
          EXPECT_EQ(error.keyPath(), "deltaT");
          EXPECT_THAT(error.what(), HasSubstr("missing required key 'deltaT'"));
          throw;
        }
      },
      InputError);
}

TEST(ControlDict, EndTimeMustBeAfterStartTime) {
  const InputError error = readError("startTime 0.2;\nendTime 0.1;\n");
  EXPECT_EQ(error.keyPath(), "endTime");
  EXPECT_EQ(error.where().line, 6);
  EXPECT_THAT(error.what(), HasSubstr("endTime 0.1 is not after startTime 0.2"));
  EXPECT_THAT(readError("startTime 1;\n").what(), HasSubstr("endTime 1 is not after startTime 1"));
}

TEST(ControlDict, StepAndIntervalMustBePositive) {
  for (const char* bad : {"0", "-0.01"}) {
    const InputError error = readError(std::string("deltaT ") + bad + ";\n");
    EXPECT_EQ(error.keyPath(), "deltaT");
    EXPECT_THAT(error.what(), HasSubstr("deltaT must be > 0, found " + std::string(bad)));
  }
  const InputError interval = readError("writeInterval 0;\n");
  EXPECT_EQ(interval.keyPath(), "writeInterval");
  EXPECT_THAT(interval.what(), HasSubstr("writeInterval must be > 0"));
  const InputError fraction = readError("writeInterval 2.5;\n");
  EXPECT_EQ(fraction.keyPath(), "writeInterval");
  EXPECT_THAT(fraction.what(), HasSubstr("counts time steps"));
  EXPECT_EQ(ControlDict::read(controlDictWith("writeControl runTime;\nwriteInterval 2.5;\n"))
                .writeInterval,
            2.5);
  EXPECT_EQ(readError("maxCo 0;\n").keyPath(), "maxCo");
  EXPECT_EQ(readError("maxDeltaT -1;\n").keyPath(), "maxDeltaT");
}

TEST(ControlDict, UnknownWordsListTheValidOnes) {
  const InputError writeControl = readError("writeControl clockTime;\n");
  EXPECT_EQ(writeControl.keyPath(), "writeControl");
  EXPECT_THAT(writeControl.what(),
              HasSubstr("'clockTime' is not a valid writeControl; valid words are: timeStep, "
                        "runTime, adjustableRunTime"));
  const InputError startFrom = readError("startFrom latestTme;\n");
  EXPECT_EQ(startFrom.keyPath(), "startFrom");
  EXPECT_THAT(startFrom.what(), HasSubstr("firstTime, startTime, latestTime"));
  EXPECT_THAT(startFrom.what(), HasSubstr("did you mean 'latestTime'?"));
  const InputError stopAt = readError("stopAt writeNow;\n");
  EXPECT_EQ(stopAt.keyPath(), "stopAt");
  EXPECT_THAT(stopAt.what(), HasSubstr("the only valid word is: endTime"));
  EXPECT_EQ(readError("timeFormat fixed;\n").keyPath(), "timeFormat");
  EXPECT_EQ(readError("writeFormat xml;\n").keyPath(), "writeFormat");
  EXPECT_EQ(readError("writeCompression maybe;\n").keyPath(), "writeCompression");
  EXPECT_EQ(readError("adjustTimeStep maybe;\n").keyPath(), "adjustTimeStep");
  EXPECT_EQ(readError("runTimeModifiable 2;\n").keyPath(), "runTimeModifiable");
  // Accepted and ignored: we always write binary VTK.
  EXPECT_NO_THROW(ControlDict::read(controlDictWith("writeFormat binary;\n")));
}

TEST(ControlDict, UnsupportedSettingsAreRefused) {
  const InputError purge = readError("purgeWrite 3;\n");
  EXPECT_EQ(purge.keyPath(), "purgeWrite");
  EXPECT_THAT(purge.what(), HasSubstr("never deletes time folders"));
  for (const char* precision : {"0", "18"})
    EXPECT_EQ(readError(std::string("timePrecision ") + precision + ";\n").keyPath(),
              "timePrecision");
  EXPECT_EQ(readError("writePrecision 0;\n").keyPath(), "writePrecision");
  EXPECT_EQ(readError("timePrecision 6.5;\n").keyPath(), "timePrecision");
  EXPECT_EQ(readError("functions 1;\n").keyPath(), "functions");
}

TEST(ControlDict, StartTimeFolderFollowsStartFrom) {
  TempCase tempCase;
  tempCase.addTime("0", true);
  tempCase.addTime("1e-05", true);
  tempCase.addTime("0.1", true);
  tempCase.addTime("0.333333333333", true);
  tempCase.addTime("0.5", false);  // a write that never finished
  fs::create_directories(tempCase.path() / ".tmp_0.7");
  std::ofstream(tempCase.path() / ".tmp_0.7" / "pfem.vtu") << "<VTKFile/>\n";
  using pfem::StartFrom;
  const fs::path& dir = tempCase.path();
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::firstTime, 0.1)), dir / "0");
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 0.1)), dir / "0.1");
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 0.0)), dir / "0");
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 1e-5)), dir / "1e-05");
  // Names written with another precision still match (timePrecision 6 here).
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 0.333333)),
            dir / "0.333333333333");
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 0.1 + 1e-9)),
            dir / "0.1");
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 0.5)), dir / "0.5");
  EXPECT_EQ(startTimeFolder(dir, controlStartingFrom(StartFrom::latestTime, 0.0)),
            dir / "0.333333333333");
  try {
    startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 0.15));
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("no time folder '0.15' for startTime 0.15"));
    EXPECT_THAT(error.what(), HasSubstr(dir.string()));
  }
  // 0.1001 is a different time at precision 6.
  EXPECT_THROW(startTimeFolder(dir, controlStartingFrom(StartFrom::startTime, 0.1001)), InputError);
}

TEST(ControlDict, MissingStartFolderNamesWhatWasExpected) {
  TempCase tempCase;
  using pfem::StartFrom;
  for (StartFrom startFrom : {StartFrom::firstTime, StartFrom::startTime, StartFrom::latestTime})
    EXPECT_THROW(startTimeFolder(tempCase.path(), controlStartingFrom(startFrom, 0.0)), InputError);
  tempCase.addTime("0", false);
  try {
    startTimeFolder(tempCase.path(), controlStartingFrom(StartFrom::latestTime, 0.0));
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("no complete time folder (one holding pfem.vtu)"));
    EXPECT_THAT(error.what(), HasSubstr("time folders: 0"));
  }
}

// Issue 12, row 6: a step, maximum step or write interval the time cannot advance by, and a
// maxCo that moves nothing, are refused at their key instead of running for ever.
TEST(ControlDict, StepsThatCannotAdvanceTheTimeAreRefused) {
  for (const char* key : {"deltaT", "maxDeltaT"}) {
    const InputError error = readError(std::string(key) + " 1e-300;\n");
    EXPECT_EQ(error.keyPath(), key);
    EXPECT_THAT(error.what(), HasSubstr("1e-12 of the run's time scale"));
  }
  const InputError interval = readError("writeControl runTime;\nwriteInterval 1e-300;\n");
  EXPECT_EQ(interval.keyPath(), "writeInterval");
  EXPECT_THAT(interval.what(), HasSubstr("writeInterval 1e-300 is below 1e-12"));
  // The scale is the run's: a long run, or one far from t = 0, needs longer steps.
  EXPECT_EQ(readError("endTime 1e7;\ndeltaT 1e-6;\n").keyPath(), "deltaT");
  EXPECT_EQ(readError("startTime 1e7;\nendTime 1.00001e7;\ndeltaT 1e-6;\n").keyPath(), "deltaT");
  EXPECT_EQ(ControlDict::read(controlDictWith("deltaT 1e-12;\n")).deltaT, 1e-12);
  const InputError co = readError("maxCo 1e-300;\n");
  EXPECT_EQ(co.keyPath(), "maxCo");
  EXPECT_THAT(co.what(), HasSubstr("a million steps"));
  EXPECT_EQ(ControlDict::read(controlDictWith("maxCo 5;\n")).maxCo, 5);
}
