// Bad input to the wave gauges and run-up regions (issue 11, item 6), through both front
// ends that build them: the solver (before its first step) and probeRunup (on the written
// folders). Each is refused with the file, the key, what was expected (and the nearest name
// for a misspelt material), a non-zero exit, and nothing written.
#include <gtest/gtest.h>

#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {
class GaugeBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    // The lituyaBay tutorial at 40 m: a few hundred particles, meshed in milliseconds.
    c_ = std::make_unique<CaseRunner>("lituyaBay", "-badGauge");
    c_->setEntry("system/blockPfemMeshDict", "spacing", "40");
    c_->setEntry("system/controlDict", "endTime", "0.5");
    ASSERT_EQ(c_->run("blockPfemMesh").exitStatus, 0);
    zero_ = CaseRunner::read(c_->dir() / "0" / "pfem.vtu");
  }
  // Both front ends fail with every fragment in their output, and write nothing.
  void expectRefused(const std::vector<std::string>& fragments) {
    for (const char* application : {"pfemFoamLikeSolver", "probeRunup"}) {
      const auto r = c_->run(application);
      EXPECT_NE(r.exitStatus, 0) << application << "\n" << r.output;
      for (const auto& f : fragments)
        EXPECT_NE(r.output.find(f), std::string::npos) << application << ": " << f << "\n"
                                                       << r.output;
      EXPECT_EQ(listTimeFolders(c_->dir()).size(), 1u) << application;
      EXPECT_EQ(CaseRunner::read(c_->dir() / "0" / "pfem.vtu"), zero_) << application;
      EXPECT_FALSE(std::filesystem::exists(c_->dir() / "postProcessing" / "gauges")) << application;
    }
  }
  std::unique_ptr<CaseRunner> c_;
  std::string zero_;
};
}  // namespace

// The case spans x from -600 to 2042 m: a gauge at 5000 m (say, a position measured from
// another origin) can never read anything.
TEST_F(GaugeBadInput, AGaugeOutsideTheDomain) {
  c_->setEntry("system/controlDict", "x", "(600 5000 1342)");
  expectRefused({"controlDict", "functions/gauges/x", "gauge x = 5000 is outside the case",
                 "x from -600 to 2042 m"});
}

TEST_F(GaugeBadInput, AGaugeThatIsNotANumber) {
  c_->setEntry("system/controlDict", "x", "(600 nan)");
  expectRefused({"controlDict", "functions/gauges/x"});
}

// A box whose max equals its min in x: a line, not a region.
TEST_F(GaugeBadInput, ARunupRegionWithNoArea) {
  c_->setEntry("system/controlDict", "region", "{ min (1300 0); max (1300 500)");
  expectRefused({"controlDict", "functions/runup/region/max", "the region has no area",
                 "max above min in x and in y"});
}

// A polygon whose points lie on one line has no area either.
TEST_F(GaugeBadInput, ARunupPolygonWithNoArea) {
  c_->setEntry("system/controlDict", "region", "{ points ((1300 0) (1400 100) (1500 200))");
  expectRefused({"controlDict", "functions/runup/region/points", "with an area"});
}

TEST_F(GaugeBadInput, ARunupRegionOutsideTheDomain) {
  c_->setEntry("system/controlDict", "region", "{ min (3000 0); max (3500 500)");
  expectRefused({"controlDict", "functions/runup/region", "outside the case"});
}

// The first `material` of the controlDict is the gauges': 'watr' for 'water'.
TEST_F(GaugeBadInput, AnUnknownMaterial) {
  c_->setEntry("system/controlDict", "material", "watr");
  expectRefused({"controlDict", "functions/gauges/material", "unknown material 'watr'",
                 "water, landslide", "did you mean 'water'?"});
}

TEST_F(GaugeBadInput, AnUnknownSurface) {
  c_->setEntry("system/controlDict", "surface", "colum");
  expectRefused({"controlDict", "functions/gauges/surface", "did you mean 'column'?"});
}
