// Bad input to pfemFoamLikeSolver: a clear error naming file and key, a non-zero exit,
// and nothing written or overwritten.
#include <gtest/gtest.h>

#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {
class SolverBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    c_ = std::make_unique<CaseRunner>("hydrostaticTank", "-bad");
    c_->setEntry("system/blockPfemMeshDict", "spacing", "0.02");
    c_->setEntry("system/controlDict", "endTime", "0.05");
    ASSERT_EQ(c_->run("blockPfemMesh").exitStatus, 0);
    zero_ = CaseRunner::read(c_->dir() / "0" / "pfem.vtu");
  }
  // Runs the solver, expects failure with every fragment in its output, and no change.
  void expectRefused(const std::vector<std::string>& fragments) {
    const auto r = c_->run("pfemFoamLikeSolver");
    EXPECT_NE(r.exitStatus, 0) << r.output;
    for (const auto& f : fragments)
      EXPECT_NE(r.output.find(f), std::string::npos) << f << "\n" << r.output;
    EXPECT_EQ(listTimeFolders(c_->dir()).size(), 1u);
    EXPECT_EQ(CaseRunner::read(c_->dir() / "0" / "pfem.vtu"), zero_);
  }
  std::unique_ptr<CaseRunner> c_;
  std::string zero_;
};
}  // namespace

TEST_F(SolverBadInput, UnknownPfemSolutionEntry) {
  CaseRunner::write(
      c_->dir() / "system/pfemSolution",
      CaseRunner::read(c_->dir() / "system/pfemSolution") + "\nremeshin { alpha 1.2; }\n");
  expectRefused({"pfemSolution", "remeshin", "remeshing"});
}

TEST_F(SolverBadInput, InvalidAlpha) {
  c_->setEntry("system/pfemSolution", "alpha", "-1");
  expectRefused({"pfemSolution", "remeshing/alpha"});
}

TEST_F(SolverBadInput, MissingPfemSolution) {
  std::filesystem::remove(c_->dir() / "system/pfemSolution");
  expectRefused({"pfemSolution"});
}

TEST_F(SolverBadInput, NegativeViscosity) {
  c_->setEntry("constant/transportProperties", "mu", "[1 -1 -1 0 0 0 0] -1e-3");
  expectRefused({"transportProperties", "water/mu"});
}

TEST_F(SolverBadInput, NegativeDensity) {
  c_->setEntry("constant/transportProperties", "rho", "[1 -3 0 0 0 0 0] -1000");
  expectRefused({"transportProperties", "water/rho"});
}

TEST_F(SolverBadInput, EndTimeBeforeStartTime) {
  c_->setEntry("system/controlDict", "endTime", "-0.1");
  expectRefused({"controlDict", "endTime"});
}

TEST_F(SolverBadInput, StartTimeFolderMissing) {
  c_->setEntry("system/controlDict", "startFrom", "startTime");
  c_->setEntry("system/controlDict", "startTime", "0.02");
  expectRefused({"0.02"});
}

TEST_F(SolverBadInput, LaterResultsAreNotOverwrittenUnlessAsked) {
  ASSERT_EQ(c_->run("pfemFoamLikeSolver").exitStatus, 0);
  c_->setEntry("system/controlDict", "startFrom", "startTime");
  const auto before = CaseRunner::read(c_->dir() / "0.05" / "pfem.vtu");
  const auto r = c_->run("pfemFoamLikeSolver");
  EXPECT_NE(r.exitStatus, 0);
  EXPECT_NE(r.output.find("-overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(CaseRunner::read(c_->dir() / "0.05" / "pfem.vtu"), before);
  EXPECT_EQ(c_->run("pfemFoamLikeSolver", "-overwrite").exitStatus, 0);
}

// A run that fails before its first step (issue 12, row 6: gravity 1e154 inverts every
// triangle at any dt) leaves the start folder as it was instead of rewriting it as "the
// last good state", and says so; minDeltaT is printed as a number, not as 0.000000.
TEST_F(SolverBadInput, FailureBeforeTheFirstStepLeavesTheStartFolder) {
  c_->setEntry("constant/g", "value", "(0 -1e154)");
  expectRefused({"time step below minDeltaT 1e-07", "no step was taken",
                 "the start folder 0/ is left as it was"});
}

// constant/wallConditions (fem/WallConditions.hpp): each mistake names the file, the line
// and the key, and the run writes nothing.
TEST_F(SolverBadInput, NegativeSlipCoefficient) {
  CaseRunner::write(c_->dir() / "constant/wallConditions",
                    "tank\n{\n    type slip;\n    beta -0.01;\n}\n");
  expectRefused({"wallConditions:4:", "tank/beta", ">= 0"});
}

TEST_F(SolverBadInput, UnknownWallType) {
  CaseRunner::write(c_->dir() / "constant/wallConditions", "tank { type slipp; beta 0.01; }\n");
  expectRefused(
      {"wallConditions:1:", "tank/type", "noSlip, slip, freeSlip", "did you mean 'slip'?"});
}

TEST_F(SolverBadInput, WallConditionOfNoPatch) {
  CaseRunner::write(c_->dir() / "constant/wallConditions", "tnak { type freeSlip; }\n");
  expectRefused({"wallConditions:1:", "tnak", "did you mean 'tank'?"});
}
