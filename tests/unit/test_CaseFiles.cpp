// Time folders (pfem.vtu) and the case's .pvd: exact round trips, atomic and refused
// overwrites, and the .pvd listing only complete time folders in numerical order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>

#include "core/InputError.hpp"
#include "io/CaseFiles.hpp"
#include "io/TimeFolderWriter.hpp"

namespace fs = std::filesystem;
using namespace pfem;

namespace {

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

// Bit-for-bit equality: -0.0, NaN payloads and denormals must survive the file too.
void expectSameBits(double expected, double actual, const std::string& what) {
  EXPECT_EQ(bits(expected), bits(actual)) << what << ": wrote " << expected << ", read " << actual;
}

// Doubles that a lossy path (text, float, base64 rounding) would change.
double awkwardDouble(std::mt19937_64& random, std::size_t i) {
  switch (i % 7) {
    case 0:
      return -0.0;
    case 1:
      return std::numeric_limits<double>::denorm_min() * static_cast<double>(i + 1);
    case 2:
      return std::nextafter(1.0, 2.0);
    case 3:
      return -std::numeric_limits<double>::max();
    default:
      return std::uniform_real_distribution<double>(-1e3, 1e3)(random);
  }
}

// A state with particles of two materials, wall nodes on two patches, triangles, wall
// segments and solver state; elastic stress only if asked.
CaseState randomState(unsigned seed, bool withElasticStress) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(-2.0, 5.0);
  CaseState state;
  state.time = 0.1 + 0.2;  // 0.30000000000000004: not representable in short text
  state.timeIndex = 123456789012LL;
  Nodes& nodes = state.nodes;
  nodes.materialNames = {"water", "landslide"};
  nodes.patchNames = {"left wall", "bottom"};
  const std::size_t particles = 200, walls = 40;
  for (std::size_t i = 0; i < particles + walls; ++i) {
    const bool wall = i >= particles;
    std::uint8_t flags = wall ? NodeFlag::wall : 0;
    if (!wall) {
      if (i % 3 == 0) flags |= NodeFlag::freeSurface;
      if (i % 5 == 0) flags |= NodeFlag::isolated;
      if (i % 7 == 0) flags |= NodeFlag::interface;
    }
    // Ids beyond 2^53 would be changed by a trip through double.
    const std::int64_t id = (std::int64_t{1} << 60) + static_cast<std::int64_t>(i * 3);
    nodes.x.push_back(Vector(coordinate(random), coordinate(random)));
    nodes.u.push_back(Vector(awkwardDouble(random, i), awkwardDouble(random, i + 3)));
    nodes.p.push_back(awkwardDouble(random, i + 1));
    nodes.h.push_back(0.01 + 1e-3 * coordinate(random));
    nodes.id.push_back(id);
    nodes.material.push_back(wall ? -1 : static_cast<int>(i % 2));
    nodes.patch.push_back(wall ? static_cast<int>(i % 2) : -1);
    nodes.flags.push_back(flags);
    if (withElasticStress)
      nodes.elasticStress.push_back(
          {awkwardDouble(random, i), awkwardDouble(random, i + 2), awkwardDouble(random, i + 5)});
  }
  nodes.checkConsistent();
  std::uniform_int_distribution<int> anyNode(0, static_cast<int>(particles + walls) - 1);
  for (int t = 0; t < 300; ++t)
    state.triangles.push_back({anyNode(random), anyNode(random), anyNode(random)});
  for (int s = 0; s + 1 < static_cast<int>(walls); ++s)
    state.wallSegments.push_back(
        {static_cast<int>(particles) + s, static_cast<int>(particles) + s + 1});
  state.solverState = {{"deltaT", 1.0 / 3.0}, {"stepsSinceRemesh", 17.0}, {"maxCo_used", -0.0}};
  return state;
}

void expectEqualStates(const CaseState& expected, const CaseState& actual) {
  expectSameBits(expected.time, actual.time, "time");
  EXPECT_EQ(expected.timeIndex, actual.timeIndex);
  const Nodes& a = expected.nodes;
  const Nodes& b = actual.nodes;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_NO_THROW(b.checkConsistent());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string node = "node " + std::to_string(i);
    for (int c = 0; c < 2; ++c) {
      expectSameBits(a.x[i][c], b.x[i][c], node + " x");
      expectSameBits(a.u[i][c], b.u[i][c], node + " u");
    }
    expectSameBits(a.p[i], b.p[i], node + " p");
    expectSameBits(a.h[i], b.h[i], node + " h");
    EXPECT_EQ(a.id[i], b.id[i]) << node;
    EXPECT_EQ(a.material[i], b.material[i]) << node;
    EXPECT_EQ(a.patch[i], b.patch[i]) << node;
    EXPECT_EQ(a.flags[i], b.flags[i]) << node;
  }
  ASSERT_EQ(a.elasticStress.size(), b.elasticStress.size());
  for (std::size_t i = 0; i < a.elasticStress.size(); ++i)
    for (int c = 0; c < 3; ++c)
      expectSameBits(a.elasticStress[i][c], b.elasticStress[i][c],
                     "elastic stress of node " + std::to_string(i));
  ASSERT_EQ(expected.meshedPositions.size(), actual.meshedPositions.size());
  for (std::size_t i = 0; i < expected.meshedPositions.size(); ++i)
    for (int c = 0; c < 2; ++c)
      expectSameBits(expected.meshedPositions[i][c], actual.meshedPositions[i][c],
                     "meshed position of node " + std::to_string(i));
  EXPECT_EQ(a.materialNames, b.materialNames);
  EXPECT_EQ(a.patchNames, b.patchNames);
  EXPECT_EQ(expected.triangles, actual.triangles);
  EXPECT_EQ(expected.wallSegments, actual.wallSegments);
  ASSERT_EQ(expected.solverState.size(), actual.solverState.size());
  for (const auto& [key, value] : expected.solverState) {
    ASSERT_TRUE(actual.solverState.count(key)) << key;
    expectSameBits(value, actual.solverState.at(key), key);
  }
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// Names of the hidden entries (temporaries) left in a folder.
std::vector<std::string> hiddenEntries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename().string().front() == '.') names.push_back(entry.path().filename());
  return names;
}

struct PvdEntry {
  std::string timestep, file;
};

std::vector<PvdEntry> pvdEntries(const fs::path& pvd) {
  const std::string text = readBytes(pvd);
  std::vector<PvdEntry> entries;
  const std::regex dataSet(R"re(<DataSet timestep="([^"]*)" group="" part="0" file="([^"]*)"/>)re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataSet);
       it != std::sregex_iterator(); ++it)
    entries.push_back({(*it)[1], (*it)[2]});
  return entries;
}

class CaseFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    caseDir = fs::temp_directory_path() / ("pfemCaseFiles-" + std::to_string(::getpid())) /
              info->name() / "myCase";
    fs::remove_all(caseDir);
    fs::create_directories(caseDir);
  }
  void TearDown() override { fs::remove_all(caseDir.parent_path().parent_path()); }
  fs::path caseDir;
};

TEST_F(CaseFilesTest, RoundTripWithElasticStressIsBitForBit) {
  const CaseState written = randomState(1, true);
  const fs::path folder = writeTimeFolder(caseDir, "0.3", written, false);
  EXPECT_EQ(folder, caseDir / "0.3");
  EXPECT_TRUE(fs::is_regular_file(folder / timeFolderFileName));
  expectEqualStates(written, readTimeFolder(folder));
  EXPECT_TRUE(hiddenEntries(caseDir).empty());
}

TEST_F(CaseFilesTest, RoundTripWithoutElasticStressReadsNone) {
  const CaseState written = randomState(2, false);
  writeTimeFolder(caseDir, "0", written, false);
  const CaseState read = readTimeFolder(caseDir / "0");
  EXPECT_TRUE(read.nodes.elasticStress.empty());
  expectEqualStates(written, read);
}

TEST_F(CaseFilesTest, MeshedPositionsRoundTripAndMustMatchTheNodes) {
  CaseState written = randomState(3, false);
  EXPECT_TRUE(readTimeFolder(writeTimeFolder(caseDir, "0", written, false))
                  .meshedPositions.empty());  // not given, not read
  for (const Vector& x : written.nodes.x)
    written.meshedPositions.push_back(x + Vector(1e-3, -2e-3));
  expectEqualStates(written, readTimeFolder(writeTimeFolder(caseDir, "0.1", written, false)));
  written.meshedPositions.pop_back();
  EXPECT_THROW(writeTimeFolder(caseDir, "0.2", written, false), std::logic_error);
  EXPECT_FALSE(fs::exists(caseDir / "0.2"));
}

TEST_F(CaseFilesTest, FileIsCompressedRawBinaryWithUInt64Headers) {
  writeTimeFolder(caseDir, "0", randomState(3, true), false);
  const std::string bytes = readBytes(caseDir / "0" / timeFolderFileName);
  EXPECT_NE(bytes.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(bytes.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(bytes.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_NE(bytes.find("type=\"Int64\" Name=\"nodeId\""), std::string::npos);
  EXPECT_NE(bytes.find("type=\"Float64\" Name=\"Points\""), std::string::npos);
}

TEST_F(CaseFilesTest, StateWithoutCellsOrNamesRoundTrips) {
  CaseState written;
  written.time = 1e-5;
  written.nodes.add(Vector(0.5, 0.25), Vector(0, -1), 0.1, 7, 0, -1, NodeFlag::isolated);
  writeTimeFolder(caseDir, "1e-05", written, false);
  expectEqualStates(written, readTimeFolder(caseDir / "1e-05"));
}

TEST_F(CaseFilesTest, OverwriteIsRefusedWithoutTheFlagAndLeavesTheFolderUntouched) {
  const CaseState first = randomState(4, true);
  writeTimeFolder(caseDir, "0.1", first, false);
  const std::string before = readBytes(caseDir / "0.1" / timeFolderFileName);
  writeBytes(caseDir / "0.1" / "userNote", "mine");

  EXPECT_THROW(writeTimeFolder(caseDir, "0.1", randomState(5, false), false), std::runtime_error);
  EXPECT_EQ(before, readBytes(caseDir / "0.1" / timeFolderFileName));
  EXPECT_EQ("mine", readBytes(caseDir / "0.1" / "userNote"));
  expectEqualStates(first, readTimeFolder(caseDir / "0.1"));
  EXPECT_TRUE(hiddenEntries(caseDir).empty());
}

TEST_F(CaseFilesTest, OverwriteWithTheFlagReplacesTheWholeFolder) {
  writeTimeFolder(caseDir, "0.1", randomState(4, true), false);
  writeBytes(caseDir / "0.1" / "stale", "from the old run");
  const CaseState second = randomState(5, false);
  writeTimeFolder(caseDir, "0.1", second, true);
  expectEqualStates(second, readTimeFolder(caseDir / "0.1"));
  EXPECT_FALSE(fs::exists(caseDir / "0.1" / "stale"));
  EXPECT_TRUE(hiddenEntries(caseDir).empty());
}

TEST_F(CaseFilesTest, PvdListsExactlyTheTimeFoldersInNumericalOrder) {
  const CaseState state = randomState(6, false);
  // Written out of order; "10" < "2" by name but not by value.
  for (const char* name : {"10", "0.05", "2", "0", "1e-05", "0.1"})
    writeTimeFolder(caseDir, name, state, false);
  fs::create_directory(caseDir / "0.3");     // a time folder without pfem.vtu: not listed
  fs::create_directory(caseDir / "system");  // not a time name
  // A temporary left by a killed run (another process): hidden, never listed.
  fs::create_directory(caseDir / ".0.2.tmp-999999");
  fs::copy_file(caseDir / "0" / timeFolderFileName,
                caseDir / ".0.2.tmp-999999" / timeFolderFileName);

  const fs::path pvd = writePvd(caseDir);
  EXPECT_EQ(pvd, caseDir / "myCase.pvd");
  const std::vector<PvdEntry> entries = pvdEntries(pvd);
  const std::vector<std::string> expectedNames{"0", "1e-05", "0.05", "0.1", "2", "10"};
  const std::vector<double> expectedValues{0.0, 1e-5, 0.05, 0.1, 2.0, 10.0};
  ASSERT_EQ(entries.size(), expectedNames.size()) << readBytes(pvd);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].file, expectedNames[i] + "/pfem.vtu");
    // %.17g reads back as the very same double.
    expectSameBits(expectedValues[i], std::stod(entries[i].timestep), entries[i].timestep);
  }
  EXPECT_NE(readBytes(pvd).find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_EQ(hiddenEntries(caseDir), std::vector<std::string>{".0.2.tmp-999999"});
}

TEST_F(CaseFilesTest, PvdIsRewrittenWhenFoldersChangeAndNamedAfterTheCase) {
  writeTimeFolder(caseDir, "0", randomState(7, false), false);
  // "." as case folder: the name still comes from the folder itself.
  const fs::path current = fs::current_path();
  fs::current_path(caseDir);
  const fs::path pvd = writePvd(".");
  fs::current_path(current);
  EXPECT_EQ(pvd.filename(), "myCase.pvd");
  EXPECT_EQ(pvdEntries(caseDir / "myCase.pvd").size(), 1u);
  writeTimeFolder(caseDir, "0.5", randomState(7, false), false);
  writePvd(caseDir);
  EXPECT_EQ(pvdEntries(caseDir / "myCase.pvd").size(), 2u);
}

TEST_F(CaseFilesTest, LeftoverTemporaryOfTheSameTimeDoesNotBlockAWrite) {
  fs::create_directory(caseDir / ".0.1.tmp-1");
  writeBytes(caseDir / ".0.1.tmp-1" / timeFolderFileName, "half written");
  const CaseState state = randomState(8, true);
  writeTimeFolder(caseDir, "0.1", state, false);
  expectEqualStates(state, readTimeFolder(caseDir / "0.1"));
}

TEST_F(CaseFilesTest, MissingFolderOrFileIsAnInputError) {
  EXPECT_THROW(readTimeFolder(caseDir / "0.7"), InputError);
  fs::create_directory(caseDir / "0.7");
  EXPECT_THROW(readTimeFolder(caseDir / "0.7"), InputError);
}

// readTimeFolder must throw an InputError that names the file it could not read.
void expectInputErrorNaming(const fs::path& folder, const fs::path& file) {
  try {
    readTimeFolder(folder);
    ADD_FAILURE() << "no InputError for " << file;
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, file.string()) << error.what();
  }
}

TEST_F(CaseFilesTest, GarbageEmptyOrTruncatedFileIsAnInputError) {
  fs::create_directory(caseDir / "1");
  const fs::path file = caseDir / "1" / timeFolderFileName;
  writeBytes(file, "");
  expectInputErrorNaming(caseDir / "1", file);
  writeBytes(file, "this is not a VTK file\n\x01\x02\x03");
  expectInputErrorNaming(caseDir / "1", file);

  writeTimeFolder(caseDir, "2", randomState(9, true), false);
  const std::string good = readBytes(caseDir / "2" / timeFolderFileName);
  writeBytes(file, good.substr(0, good.size() / 2));
  expectInputErrorNaming(caseDir / "1", file);
  // Damaged compressed data (and block headers) in an otherwise complete file.
  std::string damaged = good;
  const std::size_t dataStart = damaged.find("<AppendedData encoding=\"raw\">");
  ASSERT_NE(dataStart, std::string::npos);
  for (std::size_t i = dataStart + 100; i < damaged.size() - 100; i += 97) damaged[i] ^= 0x5a;
  writeBytes(file, damaged);
  expectInputErrorNaming(caseDir / "1", file);
}

TEST_F(CaseFilesTest, FileWithoutARequiredArrayIsAnInputErrorNamingIt) {
  writeTimeFolder(caseDir, "0", randomState(10, false), false);
  const fs::path file = caseDir / "0" / timeFolderFileName;
  std::string bytes = readBytes(file);
  const std::size_t name = bytes.find("Name=\"nodeId\"");
  ASSERT_NE(name, std::string::npos);
  bytes.replace(name, 13, "Name=\"nodeXd\"");  // same length: the offsets stay valid
  writeBytes(file, bytes);
  try {
    readTimeFolder(caseDir / "0");
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("nodeId"), std::string::npos) << error.what();
    EXPECT_EQ(error.where().file, file.string());
  }
}

TEST_F(CaseFilesTest, BadArgumentsAreRefusedBeforeAnythingIsWritten) {
  const CaseState state = randomState(11, false);
  EXPECT_THROW(writeTimeFolder(caseDir, "latest", state, false), std::invalid_argument);
  EXPECT_THROW(writeTimeFolder(caseDir / "absent", "0", state, false), InputError);
  CaseState reserved = state;
  reserved.solverState["time"] = 1.0;
  EXPECT_THROW(writeTimeFolder(caseDir, "0", reserved, false), std::invalid_argument);
  CaseState badCell = state;
  badCell.triangles.push_back({0, 1, static_cast<int>(state.nodes.size())});
  EXPECT_THROW(writeTimeFolder(caseDir, "0", badCell, false), std::logic_error);
  EXPECT_TRUE(fs::is_empty(caseDir));
}

// The background writer: what it leaves is what writeTimeFolder and writePvd leave, even
// though the caller changes its state right after handing it over.
TEST_F(CaseFilesTest, BackgroundWriterWritesCopiesInOrderAndListsThemInThePvd) {
  CaseState state = randomState(12, true);
  std::vector<CaseState> handedOver;
  {
    TimeFolderWriter writer(caseDir);
    for (const char* name : {"0", "0.1", "0.2"}) {
      handedOver.push_back(state);
      writer.write(name, state, false);
      state.nodes.p.assign(state.nodes.size(), -7.0);  // the solver steps on meanwhile
      state.time += 0.1;
    }
    writer.finish();
    EXPECT_GT(writer.writingSeconds(), 0.0);
  }
  const char* names[] = {"0", "0.1", "0.2"};
  for (int k = 0; k < 3; ++k) expectEqualStates(handedOver[k], readTimeFolder(caseDir / names[k]));
  const auto entries = pvdEntries(caseDir / "myCase.pvd");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries.back().file, std::string("0.2/") + timeFolderFileName);
  EXPECT_TRUE(hiddenEntries(caseDir).empty());
}

// An error on the writing thread reaches the caller at the next write or at finish(), and
// the refused folder is left as it was.
TEST_F(CaseFilesTest, BackgroundWriterRethrowsTheErrorOfAWriteAndKeepsTheOldFolder) {
  writeTimeFolder(caseDir, "0.1", randomState(13, false), false);
  const std::string before = readBytes(caseDir / "0.1" / timeFolderFileName);
  TimeFolderWriter writer(caseDir);
  writer.write("0.1", randomState(14, false), false);  // exists, and no overwrite
  EXPECT_THROW(writer.finish(), std::runtime_error);
  EXPECT_EQ(before, readBytes(caseDir / "0.1" / timeFolderFileName));
  EXPECT_NO_THROW(writer.finish());  // reported once

  writer.write("0.1", randomState(15, false), false);
  EXPECT_THROW(writer.write("0.2", randomState(15, false), false), std::runtime_error);
  EXPECT_FALSE(fs::exists(caseDir / "0.2"));  // not started after the error
  writer.write("0.2", randomState(15, false), false);
  EXPECT_NO_THROW(writer.finish());
  EXPECT_TRUE(fs::exists(caseDir / "0.2" / timeFolderFileName));
}

}  // namespace
