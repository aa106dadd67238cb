// compareFront: scores a case's surge front (a frontPosition function's front.dat) against
// measured points in dimensionless form Z = x / a, T = t sqrt(2 g / a) (Martin & Moyce
// 1952), after the best single delay of the simulated curve (see post/FrontComparison.hpp).
// Writes postProcessing/<front>/comparison.dat and prints the errors.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/InputError.hpp"
#include "io/Arguments.hpp"
#include "io/Gravity.hpp"
#include "post/DataFile.hpp"
#include "post/FrontComparison.hpp"

namespace fs = std::filesystem;
using namespace pfem;

namespace {

// Every postProcessing/<function>/<startTime>/front.dat of the case, merged in time order
// (a restarted run continues in a folder of its own).
std::map<double, double> readFront(const fs::path& caseDir, const std::string& function) {
  const fs::path folder = caseDir / "postProcessing" / function;
  if (!fs::is_directory(folder))
    throw InputError("no " + folder.string() + ": run the solver with a frontPosition function '" +
                     function + "' in system/controlDict");
  std::map<double, double> curve;
  for (const auto& start : fs::directory_iterator(folder)) {
    std::ifstream in(start.path() / "front.dat");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream s(line);
      double t, x;
      if (s >> t >> x && std::isfinite(x)) curve[t] = x;
    }
  }
  if (curve.size() < 2) throw InputError("fewer than two front positions under " + folder.string());
  return curve;
}

// CSV with a "T,Z" header line and '#' comments.
void readReference(const fs::path& file, std::vector<double>& T, std::vector<double>& Z) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the reference " + file.string());
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
    double t, z;
    char comma;
    std::istringstream s(line);
    if (!(s >> t >> comma >> z) || comma != ',')
      throw InputError(SourceLocation{file.string(), lineNumber, 1}, "",
                       "expected 'T,Z', found '" + line + "'");
    // Errors are relative to Z: a Z of 0 would make them infinite.
    if (!std::isfinite(t) || !(z > 0) || !std::isfinite(z))
      throw InputError(SourceLocation{file.string(), lineNumber, 1}, "",
                       "expected a finite T and a Z > 0, found '" + line + "'");
    T.push_back(t);
    Z.push_back(z);
  }
  if (T.empty()) throw InputError("no T,Z points in the reference " + file.string());
}

// The -length value: a positive finite number, all of it.
double readLength(const std::string& text) {
  std::size_t used = 0;
  double a = 0;
  try {
    a = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(a) || !(a > 0))
    throw InputError("-length must be a positive number of metres (the column width), found '" +
                     text + "'");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  return runApplication("compareFront", [&] {
    Arguments args(
        "compareFront",
        "Scores a surge front against Martin & Moyce-type data (Z = x/a, T = t sqrt(2g/a))");
    args.addOption("length", "a", "the column width a [m] that makes x and t dimensionless");
    args.addOption("reference", "FILE",
                   "CSV of T,Z points (default: <case>/martinMoyce1952_front.csv)");
    args.addOption("function", "NAME", "the frontPosition function (default: front)");
    args.parse(argc, argv);
    const fs::path caseDir = args.caseDir();
    if (!args.has("length")) throw InputError("-length a is required (the column width in m)");
    const double a = readLength(args.option("length"));
    const std::string function = args.has("function") ? args.option("function") : "front";
    const fs::path reference = args.has("reference") ? fs::path(args.option("reference"))
                                                     : caseDir / "martinMoyce1952_front.csv";
    const fs::path gravityFile = caseDir / "constant" / "g";
    const double g = readGravity(Dictionary::fromFile(gravityFile)).norm();
    const double timeScale = std::sqrt(2 * g / a);
    if (!(g > 0) || !std::isfinite(timeScale) || !(timeScale > 0))
      throw InputError(SourceLocation{gravityFile.string()}, "value",
                       "compareFront needs gravity: T = t sqrt(2 g / a) is " +
                           std::to_string(timeScale) + " t with |g| = " + std::to_string(g) +
                           " m/s^2");

    std::vector<double> simT, simZ, refT, refZ;
    for (const auto& [t, x] : readFront(caseDir, function)) {
      simT.push_back(t * timeScale);
      simZ.push_back(x / a);
    }
    readReference(reference, refT, refZ);
    const FrontComparison c = compareFront(simT, simZ, refT, refZ);
    // A run that stopped early (or one of another scale) overlaps no measured point; a
    // comparison of none is not a score.
    if (c.points == 0 || !std::isfinite(c.rawError) || !std::isfinite(c.delayedError))
      throw InputError(
          "no measured point of " + reference.string() +
          " with T in [0.8, 3.3] falls within the simulated front, which covers T in [" +
          std::to_string(simT.front()) + ", " + std::to_string(simT.back()) + "] (t in [" +
          std::to_string(simT.front() / timeScale) + ", " +
          std::to_string(simT.back() / timeScale) + "] s, postProcessing/" + function +
          "/*/front.dat) with a = " + std::to_string(a) +
          " m: run the case to t >= " + std::to_string(3.3 / timeScale) + " s, or check -length");

    DataFile table(caseDir / "postProcessing" / function / "comparison.dat",
                   {"T", "Z_reference", "Z_simulated", "Z_simulated_delayed"},
                   {"Front against " + reference.filename().string() +
                        ": T = t sqrt(2g/a), Z = x/a, a = " + std::to_string(a) + " m",
                    "relative RMS error over T in [0.8, 3.3]: raw " + std::to_string(c.rawError) +
                        ", after delay dT = " + std::to_string(c.delay) + ": " +
                        std::to_string(c.delayedError)});
    for (std::size_t k = 0; k < refT.size(); ++k)
      table.append({refT[k], refZ[k], interpolate(simT, simZ, refT[k]),
                    interpolate(simT, simZ, refT[k] - c.delay)});
    table.flush();
    std::printf(
        "front error (relative RMS of Z over %d points, T in [0.8, 3.3]): raw %.2f%%, "
        "after delay dT = %.3f: %.2f%%\n",
        c.points, 100 * c.rawError, c.delay, 100 * c.delayedError);
    std::printf("wrote %s\n", table.path().c_str());
    return 0;
  });
}
