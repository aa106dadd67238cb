// The mass of a material in a region (post/MassInRegion.hpp): which particles count, the
// half-plane beyond a patch, the function object's file, and its bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/InputError.hpp"
#include "post/DataFile.hpp"
#include "post/FunctionObject.hpp"
#include "post/MassInRegion.hpp"

using namespace pfem;
namespace fs = std::filesystem;
using testing::HasSubstr;

namespace {

// Sand particles (material 0) at x = 0.5, 1.5, 2.5 (h = 0.1, 0.1, 0.2), a water particle at
// x = 2.5, and a wall `obstacle` from (2, 0) up to (2, 1) in two segments, after a wall
// `bed` from (0, 0) to (2, 0) whose last node is the obstacle's first (the bed owns it).
// Two triangles: three sand particles around x = 0.4 (area 0.02), and two sand particles
// with the water particle around x = 2.4 (area 0.015, two thirds of it sand).
CaseState scene() {
  CaseState state;
  Nodes& n = state.nodes;
  n.materialNames = {"sand", "water"};
  n.patchNames = {"bed", "obstacle"};
  auto wall = [&](double x, double y, int patch) {
    n.add(Vector(x, y), Vector::Zero(), 0.5, int(n.size()), -1, patch, NodeFlag::wall);
    return int(n.size()) - 1;
  };
  const int b0 = wall(0, 0, 0), corner = wall(2, 0, 0);
  const int o1 = wall(2, 0.5, 1), o2 = wall(2, 1, 1);
  state.wallSegments = {{b0, corner}, {corner, o1}, {o1, o2}};
  n.add(Vector(0.5, 0.1), Vector::Zero(), 0.1, int(n.size()), 0, -1, 0);
  n.add(Vector(1.5, 0.1), Vector::Zero(), 0.1, int(n.size()), 0, -1, 0);
  n.add(Vector(2.5, 0.1), Vector::Zero(), 0.2, int(n.size()), 0, -1, NodeFlag::isolated);
  n.add(Vector(2.5, 0.2), Vector::Zero(), 0.1, int(n.size()), 1, -1, 0);
  n.add(Vector(0.3, 0.1), Vector::Zero(), 0.1, int(n.size()), 0, -1, 0);
  n.add(Vector(0.5, 0.3), Vector::Zero(), 0.1, int(n.size()), 0, -1, 0);
  n.add(Vector(2.2, 0.1), Vector::Zero(), 0.1, int(n.size()), 0, -1, 0);
  const int s1 = 4, s3 = 6, water = 7, s4 = 8, s5 = 9, s6 = 10;
  state.triangles = {{s4, s1, s5}, {s6, s3, water}};
  return state;
}

class TempCase {
 public:
  TempCase() {
    dir_ = fs::temp_directory_path() / ("pfem_test_MassInRegion_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "constant");
    std::ofstream(dir_ / "constant" / "transportProperties")
        << "phases (sand water);\n"
           "sand { transportModel BinghamMohrCoulomb; rho 1500; mu 1; phi 35; c 0; n 20; }\n"
           "water { transportModel Newtonian; rho 1000; mu 1e-3; }\n";
  }
  ~TempCase() { fs::remove_all(dir_); }
  FunctionContext context() const {
    return {dir_, "0", {"sand", "water"}, {"bed", "obstacle"}, std::nullopt};
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

}  // namespace

TEST(MassInRegion, CountsTheMaterialsParticlesInTheRegionWithTheirSpacingSquared) {
  const CaseState state = scene();
  Region box;
  box.box = BoundingBox{Vector(1, 0), Vector(3, 1)};
  const RegionContent inBox = regionContent(state.nodes, state.triangles, 0, box);
  EXPECT_EQ(inBox.particles, 3u);                      // 1.5, 2.2 and the one at 2.5
  EXPECT_NEAR(inBox.area, 0.01 + 0.01 + 0.04, 1e-15);  // h^2 each; water and walls never
  EXPECT_NEAR(inBox.totalArea, 0.01 * 5 + 0.04, 1e-15);
  // Meshed: two thirds of the triangle at x = 2.4 (its centroid is in the box), not the one
  // at x = 0.4; particles in no triangle (1.5) are not in the mesh.
  EXPECT_NEAR(inBox.meshedArea, 0.015 * 2 / 3, 1e-15);
  Region all;
  all.box = BoundingBox{Vector(-1, -1), Vector(4, 4)};
  EXPECT_NEAR(regionContent(state.nodes, state.triangles, 0, all).meshedArea, 0.02 + 0.01, 1e-15);
  Region half;
  half.point = Vector(2, 0);
  half.normal = Vector(1, 0);
  EXPECT_EQ(regionContent(state.nodes, state.triangles, 0, half).particles, 2u);
  EXPECT_EQ(regionContent(state.nodes, state.triangles, 1, half).particles, 1u);  // the water
}

TEST(MassInRegion, TheHalfPlaneBeyondAPatchIsOnTheSideOfItsPolyline) {
  const CaseState state = scene();
  const Dictionary dict = Dictionary::fromString("patch obstacle; side right;");
  // From (2, 0) up to (2, 1): its right is +x, whichever patch owns the corner node.
  const Region right = halfPlaneBeyondPatch(state, 1, true, dict);
  EXPECT_NEAR(right.normal.x(), 1.0, 1e-15);
  EXPECT_NEAR(right.normal.y(), 0.0, 1e-15);
  EXPECT_TRUE(right.contains(Vector(2.5, 0.1)));
  EXPECT_FALSE(right.contains(Vector(1.5, 0.1)));
  const Region left = halfPlaneBeyondPatch(state, 1, false, dict);
  EXPECT_TRUE(left.contains(Vector(1.5, 0.1)));
  CaseState dry = scene();
  dry.wallSegments.resize(1);  // the obstacle has none
  EXPECT_THAT([&] { halfPlaneBeyondPatch(dry, 1, true, dict); },
              testing::ThrowsMessage<InputError>(HasSubstr("has no wall segments")));
}

TEST(MassInRegion, WritesTheMassInKgPerMetreAndOverTheWidth) {
  const TempCase c;
  CaseState state = scene();
  state.time = 0.5;
  {
    MassInRegion f("over",
                   Dictionary::fromString("type massInRegion; material sand; width 0.3;"
                                          "halfPlane { patch obstacle; side right; }"),
                   c.context());
    f.execute(state);
    f.flush();
    EXPECT_THAT(f.summary(), HasSubstr("largest meshed mass in the region 15 kg/m at t = 0.5 s"));
  }
  std::ifstream in(postProcessingFile(c.dir(), "over", "0", "massInRegion.dat"));
  std::string line, last;
  std::string header;
  while (std::getline(in, line)) {
    if (line.rfind("# time", 0) == 0) header = line;
    if (!line.empty() && line[0] != '#') last = line;
  }
  EXPECT_EQ(header, "# time mass particleMass particles particleMassTotal massWidth");
  std::istringstream row(last);
  double t, mass, particleMass, particles, total, width;
  row >> t >> mass >> particleMass >> particles >> total >> width;
  EXPECT_DOUBLE_EQ(t, 0.5);
  EXPECT_NEAR(mass, 1500 * 0.01, 1e-9);                   // the sand's share of the triangle at 2.4
  EXPECT_NEAR(particleMass, 1500 * (0.01 + 0.04), 1e-9);  // the particles at 2.2 and 2.5
  EXPECT_EQ(particles, 2);
  EXPECT_NEAR(total, 1500 * 0.09, 1e-9);
  EXPECT_NEAR(width, 0.3 * 1500 * 0.01, 1e-9);
}

// The list the solver runs after each step times each function, so that the run's summary
// can say what a function object costs: the names in the dictionary's order, each with its
// seconds, which add up to the total.
TEST(MassInRegion, TheFunctionListTimesEachFunctionByName) {
  const TempCase c;
  CaseState state = scene();
  const Dictionary functions = Dictionary::fromString(
      "over { type massInRegion; material sand; halfPlane { patch obstacle; side right; } }"
      "back { type massInRegion; material sand; halfPlane { patch obstacle; side left; } }");
  FunctionObjectList list(&functions, c.context());
  ASSERT_EQ(list.size(), 2u);
  for (int step = 1; step <= 3; ++step) {
    state.time = 0.1 * step;
    list.execute(state);
  }
  const std::string timing = list.timing();
  EXPECT_THAT(timing, testing::MatchesRegex("over [0-9.]+ s, back [0-9.]+ s"));
  double over = 0, back = 0;
  ASSERT_EQ(std::sscanf(timing.c_str(), "over %lf s, back %lf s", &over, &back), 2);
  EXPECT_GE(over, 0.0);
  EXPECT_NEAR(list.seconds(), over + back, 2e-3);  // each printed to a millisecond
  EXPECT_EQ(FunctionObjectList(nullptr, c.context()).timing(), "");
}

TEST(MassInRegion, BadInputIsRefusedWithWhatWasExpected) {
  const TempCase c;
  auto error = [&](const std::string& text) {
    try {
      MassInRegion("over", Dictionary::fromString(text), c.context());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("type massInRegion; material sand;"), HasSubstr("expected one region"));
  EXPECT_THAT(error("type massInRegion; material sand; box { min (0 0); max (1 1); } "
                    "halfPlane { point (0 0); normal (1 0); }"),
              HasSubstr("expected one region"));
  EXPECT_THAT(error("type massInRegion; material sant; box { min (0 0); max (1 1); }"),
              HasSubstr("unknown material 'sant'"));
  EXPECT_THAT(error("type massInRegion; material sand; halfPlane { patch obstacel; side right; }"),
              HasSubstr("did you mean 'obstacle'?"));
  EXPECT_THAT(error("type massInRegion; material sand; halfPlane { patch obstacle; side up; }"),
              HasSubstr("expected left or right"));
  EXPECT_THAT(error("type massInRegion; material sand; halfPlane { point (0 0); normal (0 0); }"),
              HasSubstr("expected a non-zero vector"));
  EXPECT_THAT(error("type massInRegion; material sand; width -1; box { min (0 0); max (1 1); }"),
              HasSubstr("expected a positive out-of-plane width"));
  EXPECT_THAT(error("type massInRegion; material sand; regoin 1; box { min (0 0); max (1 1); }"),
              HasSubstr("regoin"));
}
