// compareFront on degenerate input (issue 12, row 11): a front that overlaps no measured
// point, a reference Z of 0, a -length that is not a length, no gravity. Each is a clear
// error with a non-zero exit, never an "inf%" score, and no comparison.dat is written.
// The fronts are written by hand: no solver run is needed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "support/CaseRunner.hpp"

namespace fs = std::filesystem;
using pfem::test::CaseRunner;
using testing::HasSubstr;
using testing::Not;

namespace {

constexpr double columnWidth = 0.05715;  // damBreak's a [m]

// A front x(t) = a (1 + 20 t) sampled every 5 ms up to `endTime`.
std::string frontFile(double endTime) {
  std::string text = "# time front\n";
  for (int k = 0; k * 0.005 <= endTime + 1e-12; ++k) {
    const double t = k * 0.005;
    text += std::to_string(t) + " " + std::to_string(columnWidth * (1 + 20 * t)) + "\n";
  }
  return text;
}

class CompareFront : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(front_.parent_path());
    CaseRunner::write(front_, frontFile(0.2));  // T up to 3.7: every point compared
  }
  // Runs compareFront, expects failure with every fragment in its output, no "inf%" and
  // no comparison written.
  void expectRefused(const std::string& arguments, const std::vector<std::string>& fragments) {
    const auto r = c_.run("compareFront", arguments);
    EXPECT_NE(r.exitStatus, 0) << r.output;
    for (const auto& f : fragments) EXPECT_THAT(r.output, HasSubstr(f));
    EXPECT_THAT(r.output, Not(HasSubstr("inf%")));
    EXPECT_FALSE(fs::exists(c_.dir() / "postProcessing/front/comparison.dat"));
  }
  CaseRunner c_{"damBreak", "-compareFront"};
  fs::path front_ = c_.dir() / "postProcessing/front/0/front.dat";
};

}  // namespace

TEST_F(CompareFront, AFullFrontIsScored) {
  const auto r = c_.run("compareFront", "-length 0.05715");
  ASSERT_EQ(r.exitStatus, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("after delay dT"));
  EXPECT_TRUE(fs::exists(c_.dir() / "postProcessing/front/comparison.dat"));
}

TEST_F(CompareFront, AFrontThatStoppedBeforeTheMeasuredPointsIsAnError) {
  // A run that failed early: t up to 0.02 s, T up to 0.37, the first point at T = 0.8.
  CaseRunner::write(front_, frontFile(0.02));
  expectRefused("-length 0.05715",
                {"no measured point", "martinMoyce1952_front.csv", "front.dat", "run the case"});
}

TEST_F(CompareFront, ALengthOfAnotherScaleOverlapsNothingAndIsAnError) {
  expectRefused("-length 1000", {"no measured point", "check -length"});
}

TEST_F(CompareFront, AReferenceZOfZeroIsAnError) {
  const fs::path reference = c_.dir() / "zero.csv";
  CaseRunner::write(reference, "T,Z\n1.0,1.5\n2.0,0\n");
  expectRefused("-length 0.05715 -reference " + reference.string(), {"zero.csv:3", "Z > 0"});
}

TEST_F(CompareFront, ALengthThatIsNotAPositiveNumberIsAnError) {
  for (const char* length : {"abc", "0.05m", "-1", "0", "nan", "inf"})
    expectRefused(std::string("-length ") + length, {"-length must be a positive number"});
}

TEST_F(CompareFront, ZeroGravityIsAnError) {
  c_.setEntry("constant/g", "value", "(0 0)");
  expectRefused("-length 0.05715", {"constant/g", "needs gravity"});
}
