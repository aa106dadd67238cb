// constant/groundMotion (fem/GroundMotion, fem/BodyForce): the table and harmonic records,
// their values, exact means over a step and step limits, the data file reader
// (io/TableFile), and each bad input refused at its file, line and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "core/InputError.hpp"
#include "fem/BodyForce.hpp"
#include "fem/GroundMotion.hpp"
#include "io/TableFile.hpp"
#include "solve/TimeStepControl.hpp"
#include "support/LatticeTank.hpp"

using namespace pfem;
namespace fs = std::filesystem;

namespace {

GroundMotion fromText(const std::string& text) {
  return GroundMotion::read(Dictionary::fromString(text, "groundMotion"));
}

// The message of the InputError `read` throws, or "" when it throws none.
std::string errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& text, const std::vector<std::string>& fragments) {
  const std::string message = errorOf([&] { fromText(text); });
  ASSERT_FALSE(message.empty()) << "accepted: " << text;
  for (const auto& f : fragments)
    EXPECT_NE(message.find(f), std::string::npos) << f << "\n" << message;
}

// A case folder with constant/g, and the given constant/groundMotion and data file.
class CaseFolder {
 public:
  CaseFolder()
      : dir_(fs::temp_directory_path() / ("pfemGroundMotion-" + std::to_string(getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "constant");
    write("constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81);\n");
  }
  ~CaseFolder() { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  const fs::path& dir() const { return dir_; }
  GroundMotion read() const {
    return GroundMotion::read(Dictionary::fromFile(dir_ / "constant" / "groundMotion"));
  }

 private:
  fs::path dir_;
};

}  // namespace

TEST(GroundMotion, TableIsLinearBetweenRowsAndClampedOutsideByDefault) {
  const GroundMotion a = fromText("type table; values ((0 0 0) (0.5 2.0 0) (1.0 0 -1));");
  EXPECT_EQ(a.at(0.0), Vector(0, 0));
  EXPECT_EQ(a.at(0.25), Vector(1, 0));
  EXPECT_EQ(a.at(0.5), Vector(2, 0));
  EXPECT_EQ(a.at(0.75), Vector(1, -0.5));
  EXPECT_EQ(a.at(1.0), Vector(0, -1));
  // OpenFOAM's Function1 table default (outOfBounds clamp): the end values hold outside.
  EXPECT_EQ(a.at(-3.0), Vector(0, 0));
  EXPECT_EQ(a.at(7.0), Vector(0, -1));
  EXPECT_EQ(a.maxMagnitude(), 2.0);
  EXPECT_TRUE(a.isTable());
}

TEST(GroundMotion, OutOfBoundsZeroIsTheGroundAtRestBeforeAndAfterTheRecord) {
  const GroundMotion a = fromText("type table; outOfBounds zero; values ((0 1 0) (1 3 0));");
  EXPECT_EQ(a.at(-0.1), Vector(0, 0));
  EXPECT_EQ(a.at(0.5), Vector(2, 0));
  EXPECT_EQ(a.at(1.1), Vector(0, 0));
  // The mean over [-1, 2] is the record's integral (2) over 3 s.
  EXPECT_NEAR((a.meanOver(-1, 2) - Vector(2.0 / 3, 0)).norm(), 0.0, 1e-15);
  const GroundMotion clamped = fromText("type table; outOfBounds clamp; values ((0 1 0) (1 3 0));");
  EXPECT_EQ(clamped.at(-0.1), Vector(1, 0));
  EXPECT_EQ(clamped.at(1.1), Vector(3, 0));
  EXPECT_NEAR((clamped.meanOver(-1, 2) - Vector((1 + 2 + 3) / 3.0, 0)).norm(), 0.0, 1e-15);
}

TEST(GroundMotion, MeanOverAStepIsExactSoStepsAddUpToTheRecordsVelocityChange) {
  const GroundMotion a = fromText("type table; values ((0 0 0) (0.5 2.0 0) (1.0 0 0));");
  // Over [0.4, 0.6]: the trapezoids (1.6 + 2)/2 0.1 twice, over 0.2 s.
  EXPECT_NEAR((a.meanOver(0.4, 0.6) - Vector(1.8, 0)).norm(), 0.0, 1e-14);
  // Steps of any length, some much longer than the pulse: the velocity change sum dt mean
  // is the integral of a, 1 m/s, every time.
  std::mt19937 random(7);
  for (const double longest : {0.003, 0.07, 0.4, 2.5}) {
    std::uniform_real_distribution<double> step(0.1 * longest, longest);
    Vector change = Vector::Zero();
    for (double t = -0.3; t < 1.7;) {
      const double dt = step(random);
      change += dt * a.meanOver(t, t + dt);
      t += dt;
    }
    EXPECT_NEAR(change[0], 1.0, 1e-12) << longest;
    EXPECT_EQ(change[1], 0.0);
  }
  EXPECT_EQ(a.meanOver(0.25, 0.25), a.at(0.25));  // an empty step: the value there
}

TEST(GroundMotion, HarmonicRecord) {
  const GroundMotion a =
      fromText("type harmonic; amplitude (2 0); frequency 1.5; start 0.5; duration 2;");
  EXPECT_FALSE(a.isTable());
  EXPECT_EQ(a.at(0.4), Vector(0, 0));
  EXPECT_EQ(a.at(2.6), Vector(0, 0));
  const double t = 0.5 + 1 / (4 * 1.5);  // a quarter period after the start: the crest
  EXPECT_NEAR((a.at(t) - Vector(2, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(a.at(0.9)[0], 2 * std::sin(2 * M_PI * 1.5 * 0.4), 1e-15);
  // Three whole periods: no net velocity change, over the window or any span holding it.
  EXPECT_NEAR(a.meanOver(0.5, 2.5).norm(), 0.0, 1e-15);
  EXPECT_NEAR(a.meanOver(-4, 9).norm(), 0.0, 1e-15);
  // Half a period: 2 A / (2 pi f) over 1/(2 f) s, i.e. 2 A / pi.
  EXPECT_NEAR(a.meanOver(0.5, 0.5 + 1 / 3.0)[0], 4 / M_PI, 1e-14);
  // A short step: the mean is the value at its middle to second order.
  const double dt = 1e-4;
  EXPECT_NEAR(a.meanOver(0.9, 0.9 + dt)[0], a.at(0.9 + dt / 2)[0], 1e-7);
  EXPECT_EQ(a.maxMagnitude(), 2.0);
  // Dimensions may be written, and are checked.
  const GroundMotion d = fromText(
      "type harmonic; amplitude [0 1 -2 0 0 0 0] (2 0 0); frequency [0 0 -1 0 0 0 0] 1.5;"
      " start [0 0 1 0 0 0 0] 0.5; duration [0 0 1 0 0 0 0] 2;");
  EXPECT_EQ(d.at(0.9), a.at(0.9));
  // Without start and duration: from t = 0, for ever.
  const GroundMotion ever = fromText("type harmonic; amplitude (0 1); frequency 2;");
  EXPECT_NEAR(ever.at(1000.125)[1], 1.0, 1e-9);
  EXPECT_EQ(ever.at(-0.1), Vector(0, 0));
}

TEST(GroundMotion, StepsResolveTheRecord) {
  // Harmonic: a twentieth of the period while it shakes; a step before it may run up to
  // its start; after it, no limit.
  const GroundMotion h = GroundMotion::harmonic(Vector(1, 0), 2.0, 1.0, 3.0);
  EXPECT_EQ(h.maxStep(2.0), 1 / 40.0);
  EXPECT_EQ(h.maxStep(0.5), 0.5);
  EXPECT_EQ(h.maxStep(0.99), 1 / 40.0);
  EXPECT_TRUE(std::isinf(h.maxStep(4.0)));
  EXPECT_EQ(h.shortestStep(), 1 / 40.0);
  // Table with rows at 0, 1, 1.01 and 2: no step is longer than an interval it touches.
  const GroundMotion t = GroundMotion::table(
      {0, 1, 1.01, 2}, {Vector(0, 0), Vector(1, 0), Vector(-1, 0), Vector(0, 0)});
  EXPECT_EQ(t.maxStep(0.0), 1.0);
  EXPECT_EQ(t.maxStep(0.5), 0.5);  // up to the short interval, not into it
  EXPECT_NEAR(t.maxStep(0.995), 0.01, 1e-15);
  EXPECT_NEAR(t.maxStep(1.0), 0.01, 1e-15);
  EXPECT_NEAR(t.maxStep(1.005), 0.01, 1e-15);
  EXPECT_NEAR(t.maxStep(1.5), 0.99, 1e-15);
  EXPECT_EQ(t.maxStep(-5.0), 5.0);  // the clamped start, then the table's first row
  EXPECT_TRUE(std::isinf(t.maxStep(2.0)));
  EXPECT_NEAR(t.shortestStep(), 0.01, 1e-15);
  // Walking with the largest steps allowed from anywhere: no step is longer than an
  // interval it overlaps, and each step ends at or before the next row but one (it spans at
  // most two intervals).
  const std::vector<double> rows{0, 1, 1.01, 2};
  for (const double from : {-0.5, 0.0, 0.3, 0.999, 1.003}) {
    for (double time = from; time < 2.0;) {
      const double dt = t.maxStep(time);
      for (std::size_t k = 0; k + 1 < rows.size(); ++k)
        if (time < rows[k + 1] && time + dt > rows[k]) {
          EXPECT_LE(dt, rows[k + 1] - rows[k] + 1e-15) << "from " << time;
        }
      const auto next = std::upper_bound(rows.begin(), rows.end(), time);
      if (next + 1 < rows.end()) {
        EXPECT_LE(time + dt, *(next + 1) + 1e-15) << "from " << time;
      }
      time += dt;
    }
  }
}

TEST(GroundMotion, TimeStepControlTakesTheLimitWhenItAdjustsTheStep) {
  ControlDict control;
  control.endTime = 10;
  control.deltaT = 0.1;
  control.adjustTimeStep = true;
  control.maxDeltaT = 0.1;
  control.writeControl = WriteControl::timeStep;
  control.writeInterval = 1000;
  const WriteSchedule writes(control, 0, 0);
  const CaseState state = makeLatticeTank(LatticeTankOptions{});
  TimeStepControl adjusting(control, TimeStepControls{});
  EXPECT_EQ(adjusting.propose(state.nodes, 0.0, writes, 0.025), 0.025);
  EXPECT_EQ(adjusting.unclipped(), 0.025);  // a limit like maxDeltaT, not a landing
  EXPECT_EQ(adjusting.propose(state.nodes, 0.0, writes), 0.025 * 1.2);  // maxIncrease
  control.adjustTimeStep = false;                                       // deltaT as given
  TimeStepControl fixed(control, TimeStepControls{});
  EXPECT_EQ(fixed.propose(state.nodes, 0.0, writes, 0.025), 0.1);
}

TEST(BodyForce, WithoutGroundMotionIsGravityBitForBit) {
  CaseFolder c;
  const BodyForce b = BodyForce::read(c.dir());
  EXPECT_FALSE(b.groundMotion());
  EXPECT_EQ(b.at(3.0), Vector(0, -9.81));
  EXPECT_EQ(b.overStep(0.1, 0.1 + 1e-3), Vector(0, -9.81));
  EXPECT_TRUE(std::isinf(b.maxStep(0.0)));
  EXPECT_EQ(b.maxMagnitude(), 9.81);
}

TEST(BodyForce, IsGravityLessTheGroundAcceleration) {
  CaseFolder c;
  c.write("constant/groundMotion", "type table; values ((0 0 0) (1 2 0));");
  const BodyForce b = BodyForce::read(c.dir());
  ASSERT_TRUE(b.groundMotion());
  EXPECT_EQ(b.at(0.5), Vector(-1, -9.81));
  EXPECT_NEAR((b.overStep(0, 1) - Vector(-1, -9.81)).norm(), 0.0, 1e-15);
  EXPECT_EQ(b.gravity(), Vector(0, -9.81));  // the mesher's "up" does not shake
  EXPECT_EQ(b.maxMagnitude(), 9.81 + 2);
}

TEST(GroundMotion, DataFileRelativeToTheDictionaryWithComments) {
  CaseFolder c;
  c.write("constant/groundMotion", "type table; file \"accel.dat\";");
  c.write("constant/accel.dat",
          "# t [s]  ax ay [m/s^2]\n"
          "0    0    0\n"
          "\n"
          "0.5  2.0  0   # the peak\n"
          "\t1.0  0 +1e-1\r\n");
  const GroundMotion a = c.read();
  EXPECT_EQ(a.at(0.5), Vector(2, 0));
  EXPECT_EQ(a.at(1.0), Vector(0, 0.1));
  EXPECT_NE(a.describe().find("3 rows"), std::string::npos) << a.describe();
  // An absolute path works too.
  c.write("constant/groundMotion",
          "type table; file \"" + (c.dir() / "constant" / "accel.dat").string() + "\";");
  EXPECT_EQ(c.read().at(0.25), Vector(1, 0));
}

TEST(GroundMotion, BadDataFilesAreRefusedAtTheirLine) {
  CaseFolder c;
  c.write("constant/groundMotion", "type table; file \"accel.dat\";");
  const std::string data = (c.dir() / "constant" / "accel.dat").string();
  auto expect = [&](const std::string& text, const std::vector<std::string>& fragments) {
    c.write("constant/accel.dat", text);
    const std::string message = errorOf([&] { c.read(); });
    ASSERT_FALSE(message.empty()) << "accepted:\n" << text;
    for (const auto& f : fragments)
      EXPECT_NE(message.find(f), std::string::npos) << f << "\n" << message;
  };
  // The times must increase strictly: the row's own line of the data file.
  expect("# header\n0 0 0\n0.5 1 0\n0.5 2 0\n", {data + ":4:", "t = 0.5", "increase strictly"});
  expect("0 0 0\n1 1 0\n0.5 2 0\n", {data + ":3:", "increase strictly"});
  expect("0 0 0\n", {"groundMotion", "'file'", "1 row", "at least 2"});
  expect("# only comments\n\n", {"groundMotion", "0 rows", "at least 2"});
  expect("0 0 0\n1 1\n", {data + ":2:", "expected 3 columns (t ax ay), found 2"});
  expect("0 0 0 0\n1 1 0\n", {data + ":1:", "expected 3 columns", "found 4"});
  expect("0 0 0\n1 nan 0\n", {data + ":2:3:", "not a finite number"});
  expect("0 0 0\n1 0 -inf\n", {data + ":2:5:", "not a finite number"});
  expect("0 0 0\n1 1e400 0\n", {data + ":2:3:", "out of range"});
  expect("0 0 0\n1 1,5 0\n", {data + ":2:3:", "expected a number, found '1,5'"});
  // A missing file, at the key that names it.
  c.write("constant/groundMotion", "type table;\nfile \"missing.dat\";");
  const std::string missing = errorOf([&] { c.read(); });
  EXPECT_NE(missing.find("groundMotion:2:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("'file'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing.dat"), std::string::npos) << missing;
}

TEST(GroundMotion, BadDictionariesAreRefusedAtTheirKey) {
  // The times must increase strictly: at the row.
  expectRefused("type table;\nvalues ((0 0 0)\n(1 1 0)\n(1 2 0));",
                {"groundMotion:4:", "'values'", "row 3", "t = 1", "increase strictly"});
  expectRefused("type table; values ((0 0 0));", {"'values'", "1 row", "at least 2"});
  expectRefused("type table; values ();", {"'values'", "0 rows", "at least 2"});
  expectRefused("type table; values ((0 0 0) (1 1));", {"'values'", "row 2", "3 columns, found 2"});
  expectRefused("type table; values ((0 0 0) (1 1 0 0 1));", {"row 2", "found 5"});
  expectRefused("type table; values ((0 0 0) (1 nan 0));", {"row 2", "expected numbers"});
  expectRefused("type table;", {"'type'", "values", "file"});
  expectRefused("type table; values ((0 0 0) (1 1 0)); file \"a.dat\";", {"'file'", "not both"});
  expectRefused("type table; outOfBounds clammp; values ((0 0 0) (1 1 0));",
                {"'outOfBounds'", "clamp, zero", "did you mean 'clamp'"});
  expectRefused("type harmonic; amplitude (2 0); frequency -1.5;",
                {"'frequency'", "must be positive"});
  expectRefused("type harmonic; amplitude (2 0); frequency 0;", {"'frequency'", "positive"});
  expectRefused("type harmonic; amplitude (2 0); frequency 1.5; duration -2;",
                {"'duration'", "must not be negative"});
  expectRefused("type harmonic; amplitude (2 0);", {"frequency"});
  expectRefused("type harmonic; frequency 1;", {"amplitude"});
  expectRefused("type harmonic; amplitude 2; frequency 1;", {"'amplitude'", "a vector (x y)"});
  expectRefused("type harmonic; amplitude [0 1 -1 0 0 0 0] (2 0); frequency 1;",
                {"'amplitude'", "wrong dimensions", "[0 1 -2 0 0 0 0]"});
  expectRefused("type harmonic; amplitude (2 0); frequency [0 0 1 0 0 0 0] 1;",
                {"'frequency'", "wrong dimensions"});
  expectRefused("type harmonic; amplitude (2 0); frequency 1; start [0 1 0 0 0 0 0] 1;",
                {"'start'", "wrong dimensions"});
  // Unknown type and key, with the nearest valid word.
  expectRefused("type harmonik; amplitude (2 0); frequency 1;",
                {"'type'", "table, harmonic", "did you mean 'harmonic'"});
  expectRefused("type harmonic; amplitdue (2 0); frequency 1;",
                {"amplitdue", "did you mean 'amplitude'"});
  expectRefused("type table; vaules ((0 0 0) (1 1 0));", {"vaules", "did you mean 'values'"});
  expectRefused("type table; values ((0 0 0) (1 1 0)); frequency 1;", {"frequency"});
}

TEST(TableFile, RefusesTooManyRowsAndNonFiles) {
  const fs::path dir = fs::temp_directory_path() / ("pfemTableFile-" + std::to_string(getpid()));
  fs::create_directories(dir);
  EXPECT_NE(errorOf([&] {
              readTableFile(dir, {"t", "a"});
            }).find("not a regular file"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              readTableFile(dir / "none", {"t", "a"});
            }).find("no such file"),
            std::string::npos);
  {
    std::ofstream out(dir / "long.dat");
    for (std::size_t k = 0; k <= TableFile::maxRows; ++k) out << "1 2\n";
  }
  const std::string tooLong = errorOf([&] { readTableFile(dir / "long.dat", {"t", "a"}); });
  EXPECT_NE(tooLong.find("long.dat:" + std::to_string(TableFile::maxRows + 1) + ":"),
            std::string::npos)
      << tooLong;
  EXPECT_NE(tooLong.find("more than 2000000 rows"), std::string::npos) << tooLong;
  fs::remove_all(dir);
}
