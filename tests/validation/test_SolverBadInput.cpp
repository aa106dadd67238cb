// Bad input to pfemFoamLikeSolver: a clear error naming file and key, a non-zero exit,
// and nothing written or overwritten.
#include <gtest/gtest.h>

#include <filesystem>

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
    EXPECT_EQ(r.output.find("FixedPointIteration"), std::string::npos) << r.output;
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
  // One iteration never converges from the start's p = 0: every attempt fails, down to
  // minDeltaT. (It was gravity (0 -1e154), which is refused up front now.)
  CaseRunner::write(
      c_->dir() / "system/pfemSolution",
      CaseRunner::read(c_->dir() / "system/pfemSolution") + "\nnonlinear { maxIterations 1; }\n");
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

// constant/groundMotion (issue 9, item 8): each mistake is refused before the first step,
// at its file, line and key, and nothing is written.
TEST_F(SolverBadInput, GroundMotionTimesNotIncreasing) {
  CaseRunner::write(c_->dir() / "constant/groundMotion",
                    "type table;\nvalues ((0 0 0) (0.5 1 0)\n        (0.5 2 0));\n");
  expectRefused({"constant/groundMotion:3:", "'values'", "row 3", "increase strictly"});
}

TEST_F(SolverBadInput, GroundMotionDataFileWithABadLine) {
  CaseRunner::write(c_->dir() / "constant/groundMotion", "type table; file \"accel.dat\";\n");
  CaseRunner::write(c_->dir() / "constant/accel.dat", "# t ax ay\n0 0 0\n0.1 nan 0\n0.2 0 0\n");
  expectRefused({"constant/accel.dat:3:5:", "not a finite number"});
  CaseRunner::write(c_->dir() / "constant/accel.dat", "0 0 0\n0.1 1\n");
  expectRefused({"constant/accel.dat:2:", "expected 3 columns (t ax ay), found 2"});
  CaseRunner::write(c_->dir() / "constant/accel.dat", "0 0 0\n0.2 1 0\n0.1 0 0\n");
  expectRefused({"constant/accel.dat:3:", "increase strictly"});
}

TEST_F(SolverBadInput, GroundMotionUnknownTypeOrKey) {
  CaseRunner::write(c_->dir() / "constant/groundMotion",
                    "type harmonik; amplitude (1 0); frequency 2;\n");
  expectRefused({"groundMotion", "'type'", "did you mean 'harmonic'"});
  CaseRunner::write(c_->dir() / "constant/groundMotion",
                    "type harmonic; amplitude (1 0); frequency 2; durations 1;\n");
  expectRefused({"groundMotion", "durations", "did you mean 'duration'"});
  CaseRunner::write(c_->dir() / "constant/groundMotion",
                    "type harmonic; amplitude (1 0); frequency -2;\n");
  expectRefused({"groundMotion", "'frequency'", "positive"});
}

TEST_F(SolverBadInput, GroundMotionFinerThanMinDeltaT) {
  CaseRunner::write(c_->dir() / "constant/groundMotion",
                    "type table; values ((0 0 0) (1e-8 1 0) (1 0 0));\n");
  expectRefused({"groundMotion", "1e-08", "minDeltaT 1e-07", "pfemSolution"});
}

// A read-only case folder (issue 12, row 13): a clear error before the first step, not a raw
// filesystem message after several. Permission bits do not stop root, so the test makes the
// folder immutable when it runs as root (chattr +i), and skips when it can do neither.
TEST_F(SolverBadInput, ReadOnlyCaseFolder) {
  const std::string dir = c_->dir().string();
  auto writable = [&] {
    const std::string probe = dir + "/.probe";
    std::FILE* f = std::fopen(probe.c_str(), "w");
    if (!f) return false;
    std::fclose(f);
    std::remove(probe.c_str());
    return true;
  };
  std::string undo = "chmod u+w '" + dir + "'";
  ASSERT_EQ(std::system(("chmod a-w '" + dir + "'").c_str()), 0);
  if (writable() && std::system(("chattr +i '" + dir + "' 2>/dev/null").c_str()) == 0)
    undo = "chattr -i '" + dir + "' && " + undo;
  const bool readOnly = !writable();
  // CaseRunner logs into the case folder, which is read-only: the log goes elsewhere.
  const std::string log = testing::TempDir() + "readOnlyCase.log";
  const std::string command =
      std::string(PFEM_BIN_DIR) + "/pfemFoamLikeSolver -case '" + dir + "' > '" + log + "' 2>&1";
  const int status = readOnly ? std::system(command.c_str()) : 0;
  EXPECT_EQ(std::system(undo.c_str()), 0);
  if (!readOnly) GTEST_SKIP() << "cannot make a folder read-only here";
  EXPECT_NE(status, 0);
  const std::string output = CaseRunner::read(log);
  EXPECT_NE(output.find("cannot write in " + dir), std::string::npos) << output;
  EXPECT_EQ(output.find("Time ="), std::string::npos) << "steps were taken:\n" << output;
  EXPECT_EQ(listTimeFolders(c_->dir()).size(), 1u);
  EXPECT_EQ(CaseRunner::read(c_->dir() / "0" / "pfem.vtu"), zero_);
}

// Issue 12, row 6: steps and write intervals that cannot make progress are refused up front,
// at their key, and nothing is written (writeInterval 1e-300 ran for ever).
TEST_F(SolverBadInput, StepsThatCannotMakeProgress) {
  const std::string control = CaseRunner::read(c_->dir() / "system/controlDict");
  const std::string solution = CaseRunner::read(c_->dir() / "system/pfemSolution");
  auto reset = [&] {
    CaseRunner::write(c_->dir() / "system/controlDict", control);
    CaseRunner::write(c_->dir() / "system/pfemSolution", solution);
  };
  c_->setEntry("system/controlDict", "writeInterval", "1e-300");
  expectRefused({"controlDict", "'writeInterval'", "1e-12 of the run's time scale"});
  reset();
  c_->setEntry("system/controlDict", "deltaT", "1e-300");
  expectRefused({"controlDict", "'deltaT'", "1e-12"});
  reset();
  c_->setEntry("system/controlDict", "maxCo", "1e-300");
  expectRefused({"controlDict", "'maxCo'", "a million steps"});
  reset();
  c_->setEntry("system/controlDict", "maxDeltaT", "1e-8");
  expectRefused({"controlDict", "'maxDeltaT'", "below minDeltaT 1e-07", "system/pfemSolution"});
  reset();
  c_->setEntry("system/controlDict", "writeInterval", "1e-8");  // adjustableRunTime
  expectRefused({"controlDict", "'writeInterval'", "below minDeltaT 1e-07"});
  reset();
  CaseRunner::write(c_->dir() / "system/pfemSolution",
                    solution + "\ntimeStepping { minDeltaT 0.01; }\n");
  expectRefused({"controlDict", "'deltaT'", "0.001 is below minDeltaT 0.01"});
}

// Issue 12, row 7: physical scales a double holds but the solver's products overflow are
// refused up front naming the file and key (it was "FixedPointIteration: scale <= 0").
TEST_F(SolverBadInput, PhysicalScalesTheSolverCannotComputeWith) {
  const std::string g = CaseRunner::read(c_->dir() / "constant/g");
  const std::string transport = CaseRunner::read(c_->dir() / "constant/transportProperties");
  for (const char* value : {"(0 -1e308)", "(0 1e308)", "(1e200 0)", "(0 -1e154)"}) {
    c_->setEntry("constant/g", "value", value);
    expectRefused({"constant/g", "'value'", "the gravity (", "outside the range"});
  }
  c_->setEntry("constant/g", "value", "(0 -1e20)");
  expectRefused({"constant/g", "falls its spacing", "minDeltaT"});
  CaseRunner::write(c_->dir() / "constant/g", g);
  c_->setEntry("constant/transportProperties", "rho", "[1 -3 0 0 0 0 0] 1e308");
  expectRefused({"constant/transportProperties", "'water/rho'", "density 1e+308"});
  c_->setEntry("constant/transportProperties", "rho", "[1 -3 0 0 0 0 0] 1e148");
  expectRefused({"constant/transportProperties", "'water/rho'", "rho h^2 / dt"});
  CaseRunner::write(c_->dir() / "constant/transportProperties", transport);
  c_->setEntry("constant/transportProperties", "mu", "[1 -1 -1 0 0 0 0] 1e308");
  expectRefused({"constant/transportProperties", "'water/mu'", "viscosity at rest 1e+308"});
  CaseRunner::write(c_->dir() / "constant/transportProperties", transport);
  CaseRunner::write(c_->dir() / "constant/groundMotion",
                    "type harmonic; amplitude (1e200 0); frequency 1;\n");
  expectRefused({"constant/groundMotion", "largest ground acceleration 1e+200"});
}

// A friction angle of 90 degrees or more has no yield stress (tan phi is infinite or
// negative): refused at its key before the first step, nothing written (issue 9, item 8).
TEST_F(SolverBadInput, FrictionAngleOfNinetyDegrees) {
  CaseRunner::write(c_->dir() / "constant/transportProperties",
                    "phases (water);\nwater\n{\n    transportModel BinghamMohrCoulomb;\n"
                    "    rho 1000; mu 1; phi 90; c 0; n 100;\n}\n");
  expectRefused({"transportProperties:5:", "water/phi", "[0, 90)"});
}

// An impactForce function whose part of a patch has no wall segment is refused before the
// first step, at its key: a force of zero at every step would look like a dry wall.
// hydrostaticTank's one patch `tank` has 21 segments at h = 0.02 (8 down its left side, 5
// along the bed, 8 up its right side), so 500 is past them; the box lies outside the tank.
TEST_F(SolverBadInput, ImpactForcePartWithNoWallSegment) {
  const std::string control = CaseRunner::read(c_->dir() / "system/controlDict");
  for (const std::string& part :
       {std::string("segments (500 600);"), std::string("box { min (5 5); max (6 6); }")}) {
    std::string text = control;
    text.insert(text.find('{', text.find("functions")) + 1,
                "\n    part { type impactForce; patches (tank); " + part + " }\n");
    CaseRunner::write(c_->dir() / "system/controlDict", text);
    expectRefused({"controlDict", part.substr(0, part.find(' ')), "no segment", "patch 'tank'"});
    EXPECT_FALSE(std::filesystem::exists(c_->dir() / "postProcessing")) << part;
  }
}
