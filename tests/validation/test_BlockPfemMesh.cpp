// blockPfemMesh on tutorials/damBreak: the particles and the initial mesh match the
// geometry, and every kind of bad input exits non-zero with a message naming the file
// and the offending entries, leaving an existing 0/ byte for byte as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <regex>
#include <sstream>

#include "geometry/Polygon.hpp"
#include "io/CaseFiles.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;
namespace fs = std::filesystem;

namespace {

const double a = 0.05715;  // column width of the tutorial

// Replaces the first occurrence of `from` in a case file.
void replaceText(const CaseRunner& c, const std::string& file, const std::string& from,
                 const std::string& to) {
  std::string text = CaseRunner::read(c.dir() / file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "no '" << from << "' in " << file;
  CaseRunner::write(c.dir() / file, text.replace(at, from.size(), to));
}

struct Audit {
  std::size_t particles = 0, wallNodes = 0;
  double meshedArea = 0.0;
  double closestToWall = 1e300;
};

Audit audit(const CaseState& state) {
  Audit result;
  const Nodes& nodes = state.nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes.isWall(i)) {
      ++result.wallNodes;
      continue;
    }
    ++result.particles;
    for (const Segment& s : state.wallSegments)
      result.closestToWall = std::min(
          result.closestToWall, distancePointSegment(nodes.x[i], nodes.x[s[0]], nodes.x[s[1]]));
  }
  for (const Triangle& t : state.triangles) {
    const Vector ab = nodes.x[t[1]] - nodes.x[t[0]], ac = nodes.x[t[2]] - nodes.x[t[0]];
    result.meshedArea += 0.5 * cross(ab, ac);
  }
  return result;
}

}  // namespace

TEST(BlockPfemMesh, DamBreakParticlesAndMeshMatchTheGeometry) {
  for (const int perSide : {16, 8}) {
    CaseRunner c("damBreak", "-" + std::to_string(perSide));
    const double h = a / perSide;
    if (perSide != 16) {
      std::ostringstream spacing;  // all digits: a rounded h would not divide a
      spacing << std::setprecision(17) << h;
      c.setEntry("system/blockPfemMeshDict", "spacing", spacing.str());
    }
    const auto run = c.run("blockPfemMesh");
    ASSERT_EQ(run.exitStatus, 0) << run.output;
    ASSERT_TRUE(fs::exists(c.dir() / (c.dir().filename().string() + ".pvd")));

    const CaseState state = readTimeFolder(c.dir() / "0");
    state.nodes.checkConsistent();
    const Audit result = audit(state);
    // The column a x 2a in the tank's corner: (a/h)(2a/h) particles (exact by
    // construction; the test allows the 1% the brief allows for the geometry).
    const double expectedParticles = double(perSide) * 2 * perSide;
    EXPECT_NEAR(double(result.particles), expectedParticles, 0.01 * expectedParticles);
    // The mesh covers the column: 2a^2, plus two half cells (h^2/2 each) where the free
    // sides meet the walls, 1/(2 perSide^2) relative.
    EXPECT_NEAR(result.meshedArea, 2 * a * a, 0.01 * 2 * a * a);
    EXPECT_GE(result.meshedArea, 2 * a * a * (1 - 1e-12));
    EXPECT_GE(result.closestToWall, 0.5 * h * (1 - 1e-9));
    // Tank 8a + 2 x 3a long in segments of h: 14 perSide segments, one more node.
    EXPECT_EQ(result.wallNodes, std::size_t(14 * perSide + 1));
    EXPECT_EQ(state.wallSegments.size(), std::size_t(14 * perSide));

    // Wall nodes first, then particles; ids 0..N-1; the names of the case.
    for (std::size_t i = 0; i < state.nodes.size(); ++i) {
      ASSERT_EQ(state.nodes.isWall(i), i < result.wallNodes) << i;
      ASSERT_EQ(state.nodes.id[i], std::int64_t(i));
    }
    EXPECT_EQ(state.nodes.patchNames, std::vector<std::string>{"tank"});
    EXPECT_EQ(state.nodes.materialNames, std::vector<std::string>{"water"});
    for (const Triangle& t : state.triangles) {
      const Vector ab = state.nodes.x[t[1]] - state.nodes.x[t[0]];
      const Vector ac = state.nodes.x[t[2]] - state.nodes.x[t[0]];
      ASSERT_GT(cross(ab, ac), 0.0);
    }
    // The summary states the counts.
    EXPECT_NE(run.output.find(std::to_string(result.particles) + " particles"), std::string::npos)
        << run.output;
  }
}

TEST(BlockPfemMesh, ExistingInitialFolderNeedsOverwrite) {
  CaseRunner c("damBreak", "-overwrite");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const std::string before = CaseRunner::read(c.dir() / "0" / timeFolderFileName);
  const auto again = c.run("blockPfemMesh");
  EXPECT_NE(again.exitStatus, 0);
  EXPECT_NE(again.output.find("-overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(CaseRunner::read(c.dir() / "0" / timeFolderFileName), before);
  const auto replaced = c.run("blockPfemMesh", "-overwrite");
  EXPECT_EQ(replaced.exitStatus, 0) << replaced.output;
  // Same input, same output.
  EXPECT_EQ(CaseRunner::read(c.dir() / "0" / timeFolderFileName), before);
}

TEST(BlockPfemMesh, BadInputExitsWithItsMessageAndLeavesZeroUntouched) {
  struct BadInput {
    std::string what, file, from, to;
    std::vector<std::string> says;  // all must appear in the message
  };
  const std::string dict = "system/blockPfemMeshDict";
  const std::string bodyStart = "    waterColumn\n    {";
  const std::vector<BadInput> cases{
      {"overlapping bodies",
       dict,
       bodyStart,
       "    blob { material water; shape box; min (0.03 0.05); max (0.1 0.08); }\n" + bodyStart,
       {"bodies 'blob' and 'waterColumn' overlap"}},
      {"body crossing a wall",
       dict,
       "walls\n{",
       "walls\n{\n    baffle { type wall; points ((0.02 0.05) (0.2 0.05)); }",
       {"body 'waterColumn' crosses wall 'baffle'"}},
      {"zero spacing",
       dict,
       "spacing     0.003571875;",
       "spacing 0;",
       {"'spacing'", "positive length"}},
      {"negative body spacing",
       dict,
       "U        (0 0);",
       "U (0 0); spacing -0.001;",
       {"'bodies/waterColumn/spacing'", "positive length"}},
      {"unknown material",
       dict,
       "material water;",
       "material oil;",
       {"bodies/waterColumn/material", "unknown material 'oil'", "(water)"}},
      {"self-intersecting polygon",
       dict,
       "shape    box;\n        min      (0 0);\n        max      ($a $columnTop);",
       "shape polygon; points ((0.01 0.01) (0.05 0.1) (0.05 0.01) (0.01 0.1));",
       {"bodies/waterColumn/points", "intersects itself"}},
      {"empty body",
       dict,
       bodyStart,
       "    sliver { material water; shape box; min (0.3 0); max (0.35 0.0005); }\n" + bodyStart,
       {"bodies/sliver", "no particle fits in body 'sliver'"}},
      {"body below the floor, outside the domain (issue 12, row 16)",
       dict,
       "shape    box;\n        min      (0 0);\n        max      ($a $columnTop);",
       "shape box; min (0 -0.2); max ($a -0.1);",
       {"bodies/waterColumn", "particles of body 'waterColumn' lie outside the domain"}},
      {"alpha the solver refuses",
       "system/pfemSolution",
       "alpha       1.3;",
       "alpha 0.6;",
       {"remeshing/alpha", "alpha below 1/sqrt(2)"}},
      {"unknown key in a body",
       dict,
       "U        (0 0);",
       "U (0 0); colour blue;",
       {"bodies/waterColumn/colour", "unknown key 'colour'"}},
      {"misspelt top-level key",
       dict,
       "spacing     0.003571875;",
       "spacng 0.003571875;",
       {"'spacng'", "did you mean 'spacing'"}},
      {"unknown wall type",
       dict,
       "type    wall;",
       "type    slip;",
       {"walls/tank/type", "'slip' is not a valid wall type"}},
      {"box with min above max",
       dict,
       "min      (0 0);",
       "min (0.1 0);",
       {"bodies/waterColumn/max", "max > min"}},
      {"bad transport property",
       "constant/transportProperties",
       "1000;",
       "-1000;",
       {"transportProperties", "water/rho", "density"}},
  };

  for (const BadInput& bad : cases) {
    SCOPED_TRACE(bad.what);
    CaseRunner c("damBreak", "-bad");
    ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
    const fs::path vtu = c.dir() / "0" / timeFolderFileName;
    const fs::path pvd = c.dir() / (c.dir().filename().string() + ".pvd");
    const std::string vtuBefore = CaseRunner::read(vtu), pvdBefore = CaseRunner::read(pvd);
    std::size_t entriesBefore = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(c.dir())) ++entriesBefore;

    replaceText(c, bad.file, bad.from, bad.to);
    // -overwrite: the existing 0/ would be replaced if the input were not checked first.
    const auto run = c.run("blockPfemMesh", "-overwrite");
    EXPECT_NE(run.exitStatus, 0) << run.output;
    for (const std::string& text : bad.says)
      EXPECT_NE(run.output.find(text), std::string::npos) << "'" << text << "' in\n" << run.output;
    // The message points into the file: "<file>:<line>:<column>: error:".
    const std::string fileName = fs::path(bad.file).filename().string();
    EXPECT_TRUE(std::regex_search(run.output, std::regex(fileName + ":[0-9]+:[0-9]+: error")))
        << run.output;

    EXPECT_EQ(CaseRunner::read(vtu), vtuBefore);
    EXPECT_EQ(CaseRunner::read(pvd), pvdBefore);
    std::size_t entriesAfter = 0;  // no temporaries left behind (the log is the new one)
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(c.dir())) ++entriesAfter;
    EXPECT_EQ(entriesAfter, entriesBefore);
  }
}
