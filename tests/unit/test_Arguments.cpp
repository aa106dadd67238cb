// The command line every application shares: -case DIR (or --case DIR), -help, -version,
// added flags and options; bad command lines exit 1 with the usage.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "core/InputError.hpp"
#include "io/Arguments.hpp"

using pfem::Arguments;
using testing::HasSubstr;

namespace {

// argv as main() receives it, from strings.
class FakeArgv {
 public:
  FakeArgv(std::initializer_list<std::string> words) : words_(words) {
    for (std::string& word : words_) pointers_.push_back(word.data());
    pointers_.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(words_.size()); }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> words_;
  std::vector<char*> pointers_;
};

Arguments parsed(std::initializer_list<std::string> words) {
  Arguments arguments("blockPfemMesh", "Fills the bodies of a case with particles.");
  arguments.addFlag("overwrite", "replace the 0 folder");
  arguments.addOption("time", "t", "the time to process");
  FakeArgv fake(words);
  arguments.parse(fake.argc(), fake.argv());
  return arguments;
}

// Runs `parse` in a death-test child with stdout sent to stderr, where EXPECT_EXIT looks.
void parseWithStdoutOnStderr(std::initializer_list<std::string> words) {
  std::cout.rdbuf(std::cerr.rdbuf());
  parsed(words);
}

}  // namespace

TEST(Arguments, CaseDefaultsToTheCurrentFolder) {
  const Arguments arguments = parsed({"blockPfemMesh"});
  EXPECT_EQ(arguments.caseDir(), ".");
  EXPECT_EQ(arguments.application(), "blockPfemMesh");
  EXPECT_FALSE(arguments.flag("overwrite"));
  EXPECT_FALSE(arguments.has("time"));
  EXPECT_EQ(arguments.option("time"), "");
}

TEST(Arguments, CaseWithOneOrTwoDashes) {
  EXPECT_EQ(parsed({"app", "-case", "tutorials/damBreak"}).caseDir(), "tutorials/damBreak");
  EXPECT_EQ(parsed({"app", "--case", "/abs/run 1"}).caseDir(), "/abs/run 1");
  EXPECT_EQ(parsed({"app", "--case=other"}).caseDir(), "other");
  EXPECT_EQ(parsed({"app", "-case", "-weird"}).caseDir(), "-weird");
}

TEST(Arguments, AddedFlagsAndOptions) {
  const Arguments arguments = parsed({"app", "-overwrite", "-time", "0.5", "-case", "c"});
  EXPECT_TRUE(arguments.flag("overwrite"));
  EXPECT_TRUE(arguments.has("time"));
  EXPECT_EQ(arguments.option("time"), "0.5");
  EXPECT_EQ(arguments.caseDir(), "c");
  EXPECT_FALSE(arguments.has("unknown"));
}

TEST(Arguments, DefiningAnOptionTwiceIsAProgrammingError) {
  Arguments arguments("app", "test");
  arguments.addFlag("overwrite", "");
  EXPECT_THROW(arguments.addFlag("overwrite", ""), std::logic_error);
  EXPECT_THROW(arguments.addOption("case", "dir", ""), std::logic_error);
  EXPECT_THROW(arguments.addFlag("help", ""), std::logic_error);
}

TEST(ArgumentsDeathTest, HelpPrintsTheUsageAndExitsZero) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(parseWithStdoutOnStderr({"blockPfemMesh", "-help"}), testing::ExitedWithCode(0),
              "Usage: blockPfemMesh \\[OPTIONS\\]\nFills the bodies of a case with particles\\."
              "(.|\n)*-case <dir>(.|\n)*-overwrite(.|\n)*-time <t>(.|\n)*-version");
  EXPECT_EXIT(parseWithStdoutOnStderr({"blockPfemMesh", "--help"}), testing::ExitedWithCode(0),
              "Usage: blockPfemMesh");
}

TEST(ArgumentsDeathTest, VersionPrintsTheVersionAndExitsZero) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(parseWithStdoutOnStderr({"blockPfemMesh", "-version"}), testing::ExitedWithCode(0),
              std::string("^blockPfemMesh pfemFoam ") + PFEM_VERSION + "\n$");
}

TEST(ArgumentsDeathTest, BadCommandLinesExitOneWithTheUsage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(parsed({"app", "-cas", "x"}), testing::ExitedWithCode(1),
              "blockPfemMesh: unrecognised option '-cas'(.|\n)*Usage: blockPfemMesh");
  EXPECT_EXIT(parsed({"app", "-case"}), testing::ExitedWithCode(1), "case(.|\n)*Usage:");
  EXPECT_EXIT(parsed({"app", "-case", ""}), testing::ExitedWithCode(1), "empty(.|\n)*Usage:");
  EXPECT_EXIT(parsed({"app", "stray"}), testing::ExitedWithCode(1),
              "unexpected argument 'stray'(.|\n)*Usage:");
  EXPECT_EXIT(parsed({"app", "-case", "a", "-case", "b"}), testing::ExitedWithCode(1),
              "cannot be specified more than once(.|\n)*Usage:");
}

TEST(Arguments, RunApplicationReturnsTheBodysValue) {
  EXPECT_EQ(pfem::runApplication("app", [] { return 0; }), 0);
  EXPECT_EQ(pfem::runApplication("app", [] { return 3; }), 3);
}

TEST(Arguments, RunApplicationPrintsErrorsAndReturnsOne) {
  testing::internal::CaptureStderr();
  const int inputError = pfem::runApplication("pfemFoamLikeSolver", []() -> int {
    throw pfem::InputError(pfem::SourceLocation{"system/controlDict", 3, 9}, "deltaT",
                           "deltaT must be > 0");
  });
  EXPECT_EQ(inputError, 1);
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "pfemFoamLikeSolver: system/controlDict:3:9: error: in 'deltaT': deltaT must be > 0\n");
  testing::internal::CaptureStderr();
  const int otherError = pfem::runApplication(
      "probeRunup", []() -> int { throw std::runtime_error("cannot write output"); });
  EXPECT_EQ(otherError, 1);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "probeRunup: cannot write output\n");
}
