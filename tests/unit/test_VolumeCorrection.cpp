// The volume correction's rates (solve/VolumeCorrection.hpp) and its pfemSolution entries.
#include <gtest/gtest.h>

#include "core/InputError.hpp"
#include "solve/PfemSolutionControls.hpp"
#include "solve/VolumeCorrection.hpp"

using namespace pfem;

TEST(VolumeCorrection, RateUndoesTheErrorOverTheRelaxationTime) {
  VolumeCorrectionControls controls;
  controls.relaxationSteps = 4;
  VolumeCorrection correction(controls, {2.0, 1.0});
  const double step = 1e-3;
  const auto& rates = correction.dilationRates({1.9, 1.05}, step);
  // (V0 - V) / (V T), T = 4 steps: a deficit dilates, an excess contracts.
  EXPECT_NEAR(rates[0], 0.1 / (1.9 * 4 * step), 1e-12);
  EXPECT_NEAR(rates[1], -0.05 / (1.05 * 4 * step), 1e-12);
  // Over one step of the relaxation time's length the correction asks for the whole error.
  correction.stepAccepted(4 * step);
  EXPECT_NEAR(correction.requested(0), 0.1 / 2.0, 1e-12);
  EXPECT_NEAR(correction.requested(1), -0.05 / 1.0, 1e-12);
}

TEST(VolumeCorrection, NothingWhereTheVolumeIsRightOrGoneOrWhenInactive) {
  VolumeCorrection correction(VolumeCorrectionControls{}, {2.0, 1.0});
  auto rates = correction.dilationRates({2.0, 0.0}, 1e-3);
  EXPECT_EQ(rates[0], 0.0);
  EXPECT_EQ(rates[1], 0.0);  // a material with no meshed volume has nothing to dilate
  VolumeCorrection off(VolumeCorrectionControls{false, 3}, {2.0});
  EXPECT_EQ(off.dilationRates({1.5}, 1e-3)[0], 0.0);
  EXPECT_FALSE(off.active());
}

// Water that left the domain is not replaced: the correction aims at the reference it is
// given (V0 less what left), and still counts what it asks for against V0.
TEST(VolumeCorrection, AimsAtTheReferenceNotAtV0) {
  VolumeCorrectionControls controls;
  controls.relaxationSteps = 1;
  VolumeCorrection correction(controls, {2.0});
  correction.setReference({1.0});
  EXPECT_EQ(correction.dilationRates({1.0}, 1e-3)[0], 0.0);  // half left: nothing to undo
  EXPECT_NEAR(correction.dilationRates({0.9}, 1e-3)[0], 0.1 / (0.9 * 1e-3), 1e-9);
  correction.stepAccepted(1e-3);
  EXPECT_NEAR(correction.requested(0), 0.1 / 2.0, 1e-12);
  EXPECT_THROW(correction.setReference({1.0, 2.0}), std::logic_error);
}

TEST(VolumeCorrection, ReadFromPfemSolutionWithChecks) {
  const auto read = [](const std::string& text) {
    return PfemSolutionControls::read(Dictionary::fromString(text, "pfemSolution"));
  };
  const PfemSolutionControls defaults = read("");
  EXPECT_TRUE(defaults.volumeCorrection.active);
  EXPECT_EQ(defaults.volumeCorrection.relaxationSteps, 3);
  const PfemSolutionControls off = read("volumeCorrection { active no; relaxationSteps 8; }");
  EXPECT_FALSE(off.volumeCorrection.active);
  EXPECT_EQ(off.volumeCorrection.relaxationSteps, 8);
  try {
    read("volumeCorrection { relaxationSteps 0.5; }");
    FAIL() << "relaxationSteps 0.5 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("relaxationSteps"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read("volumeCorrection { relaxation 1; }"), InputError);  // unknown key
}
