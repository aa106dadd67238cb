#include "fem/GroundMotion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/NameTable.hpp"
#include "io/TableFile.hpp"

namespace pfem {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

Dimensions dimensionsOf(const ValueItem& item) {
  Dimensions found;
  for (std::size_t k = 0; k < 7 && k < item.items.size(); ++k)
    found.exponents[k] = static_cast<int>(item.items[k].number);
  return found;
}

// The components of a vector item, (x y) or OpenFOAM's (x y 0) in 2D; false when it is not
// one.
bool toVector(const ValueItem& item, Vector& v) {
  if (item.kind != ValueItem::Kind::list) return false;
  const std::size_t size = item.items.size();
  if (size != dim && !(dim == 2 && size == 3)) return false;
  for (std::size_t i = 0; i < size; ++i)
    if (item.items[i].kind != ValueItem::Kind::number) return false;
  for (int i = 0; i < dim; ++i) v[i] = item.items[i].number;
  return size == dim || item.items[2].number == 0.0;
}

// `key [0 1 -2 0 0 0 0] (x y);` or `key (x y);`: the dimensions, when given, must be those
// expected (the project's Dictionary reads dimensioned scalars only).
Vector dimensionedVector(const Dictionary& dict, const std::string& key,
                         const Dimensions& expected) {
  const Entry& entry = dict.entry(key);
  const std::vector<ValueItem>& items = entry.items();
  std::size_t i = 0;
  if (!items.empty() && items[0].kind == ValueItem::Kind::dimensions) {
    const Dimensions found = dimensionsOf(items[0]);
    if (!(found == expected))
      throw InputError(items[0].where, entry.keyPath(),
                       "wrong dimensions: found " + found.str() + ", expected " + expected.str());
    i = 1;
  }
  Vector v;
  if (items.size() != i + 1 || !toVector(items[i], v))
    throw InputError(items.size() > i ? items[i].where : entry.where(), entry.keyPath(),
                     std::string("expected ") + (dim == 2 ? "a vector (x y)" : "a vector (x y z)") +
                         ", optionally after its dimensions " + expected.str());
  return v;
}

// The rows of `values ((t ax ay) ...)`. (OpenFOAM's vector table rows (t (ax ay)) cannot be
// read: the dictionary takes `1 (2 0)` for a list that declares one item.)
void readValues(const Entry& entry, std::vector<double>& times, std::vector<Vector>& values,
                std::vector<SourceLocation>& where) {
  const std::vector<ValueItem>& items = entry.items();
  if (items.size() != 1 || items[0].kind != ValueItem::Kind::list)
    entry.error("expected a table of rows (t ax ay): ((t0 ax0 ay0) (t1 ax1 ay1) ...)");
  const std::string form = dim == 2 ? "(t ax ay)" : "(t ax ay az)";
  for (const ValueItem& row : items[0].items) {
    auto bad = [&](const std::string& what) {
      throw InputError(row.where, entry.keyPath(),
                       "row " + std::to_string(times.size() + 1) + ": " + what + "; a row is " +
                           form + " [s, m/s^2]");
    };
    if (row.kind != ValueItem::Kind::list) bad("expected a row ( ... )");
    const auto& cells = row.items;
    if (cells.size() != 1 + dim)
      bad("expected " + std::to_string(1 + dim) + " columns, found " +
          std::to_string(cells.size()));
    for (const ValueItem& cell : cells)
      if (cell.kind != ValueItem::Kind::number) bad("expected numbers");
    Vector a;
    for (int i = 0; i < dim; ++i) a[i] = cells[1 + i].number;
    times.push_back(cells[0].number);
    values.push_back(a);
    where.push_back(row.where);
  }
}

// Times strictly increasing and at least two rows; the values finite.
void checkTable(const Entry& entry, const std::vector<double>& times,
                const std::vector<Vector>& values, const std::vector<SourceLocation>& where,
                const std::string& tableName) {
  if (times.size() < 2)
    entry.error(tableName + " has " + std::to_string(times.size()) +
                (times.size() == 1 ? " row" : " rows") +
                "; a table needs at least 2 (a is linear between rows)");
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || !values[k].allFinite())
      throw InputError(where[k], entry.keyPath(),
                       "row " + std::to_string(k + 1) + " of " + tableName +
                           " holds a value that is not finite");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw InputError(where[k], entry.keyPath(),
                       "t = " + number(times[k]) + " of row " + std::to_string(k + 1) + " of " +
                           tableName + " is not after t = " + number(times[k - 1]) +
                           " of the row before: the times of a table must increase strictly");
  }
}

using Reader = GroundMotion (*)(const Dictionary&);

GroundMotion readTable(const Dictionary& dict) {
  dict.checkKeys({"type", "values", "file", "outOfBounds"});
  static const NameTable<GroundMotion::OutOfBounds> bounds(
      "outOfBounds",
      {{"clamp", GroundMotion::OutOfBounds::clamp}, {"zero", GroundMotion::OutOfBounds::zero}});
  const GroundMotion::OutOfBounds outside = bounds.select(dict, "outOfBounds", "clamp");
  const Entry* values = dict.findEntry("values");
  const Entry* file = dict.findEntry("file");
  if ((values != nullptr) == (file != nullptr))
    dict.error(values ? "file" : "type",
               values ? "give either `values ( ... );` or `file \"...\";`, not both"
                      : "a table needs its rows: `values ((t ax ay) ...);` or `file \"...\";`");
  std::vector<double> times;
  std::vector<Vector> accelerations;
  std::vector<SourceLocation> where;
  if (values) {
    readValues(*values, times, accelerations, where);
    checkTable(*values, times, accelerations, where, "the table");
  } else {
    const std::filesystem::path name = file->as<std::string>();
    if (name.empty()) file->error("the file name is empty");
    const std::filesystem::path path =
        name.is_absolute() ? name : std::filesystem::path(dict.fileName()).parent_path() / name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      file->error("no file " + path.string() +
                  " (a relative path is taken from the folder of this dictionary)");
    const TableFile data =
        readTableFile(path, dim == 2 ? std::vector<std::string>{"t", "ax", "ay"}
                                     : std::vector<std::string>{"t", "ax", "ay", "az"});
    for (std::size_t r = 0; r < data.rows(); ++r) {
      times.push_back(data(r, 0));
      Vector a;
      for (int i = 0; i < dim; ++i) a[i] = data(r, 1 + i);
      accelerations.push_back(a);
      where.push_back(SourceLocation{path.string(), data.lines[r], 1});
    }
    checkTable(*file, times, accelerations, where, path.string());
  }
  return GroundMotion::table(std::move(times), std::move(accelerations), outside);
}

GroundMotion readHarmonic(const Dictionary& dict) {
  dict.checkKeys({"type", "amplitude", "frequency", "start", "duration"});
  const Vector amplitude = dimensionedVector(dict, "amplitude", dimensions::acceleration);
  const double frequency = dict.getDimensioned("frequency", Dimensions{0, 0, -1});
  if (!(frequency > 0)) dict.error("frequency", "the frequency must be positive [1/s]");
  const double start = dict.getDimensionedOrDefault("start", dimensions::time, 0.0);
  const double duration = dict.getDimensionedOrDefault("duration", dimensions::time, infinity);
  if (!(duration >= 0)) dict.error("duration", "the duration must not be negative [s]");
  if (!std::isfinite(start + duration) && std::isfinite(duration))
    dict.error("duration", "start + duration is not a finite time");
  return GroundMotion::harmonic(amplitude, frequency, start, duration);
}

const NameTable<Reader>& types() {
  static const NameTable<Reader> table("type", {{"table", readTable}, {"harmonic", readHarmonic}});
  return table;
}

}  // namespace

GroundMotion GroundMotion::table(std::vector<double> times, std::vector<Vector> values,
                                 OutOfBounds outside) {
  if (times.size() < 2 || times.size() != values.size())
    throw std::invalid_argument("GroundMotion::table: needs at least two rows of t and a");
  for (std::size_t k = 1; k < times.size(); ++k)
    if (!(times[k] > times[k - 1]))
      throw std::invalid_argument("GroundMotion::table: the times must increase strictly");
  GroundMotion g;
  g.kind_ = Kind::table;
  g.times_ = std::move(times);
  g.values_ = std::move(values);
  g.outOfBounds_ = outside;
  return g;
}

GroundMotion GroundMotion::harmonic(const Vector& amplitude, double frequency, double start,
                                    double duration) {
  if (!(frequency > 0) || !std::isfinite(frequency) || !(duration >= 0) || !std::isfinite(start))
    throw std::invalid_argument(
        "GroundMotion::harmonic: needs frequency > 0, duration >= 0 and a finite start");
  GroundMotion g;
  g.kind_ = Kind::harmonic;
  g.amplitude_ = amplitude;
  g.frequency_ = frequency;
  g.start_ = start;
  g.end_ = start + duration;
  return g;
}

GroundMotion GroundMotion::read(const Dictionary& dict) {
  GroundMotion motion = types().select(dict, "type")(dict);
  motion.source_ = dict.fileName();
  return motion;
}

Vector GroundMotion::outside(bool before) const {
  if (outOfBounds_ == OutOfBounds::zero) return Vector::Zero();
  return before ? values_.front() : values_.back();
}

Vector GroundMotion::at(double t) const {
  if (kind_ == Kind::harmonic) {
    if (t < start_ || t > end_) return Vector::Zero();
    return amplitude_ * std::sin(2 * M_PI * frequency_ * (t - start_));
  }
  if (t < times_.front()) return outside(true);
  if (t > times_.back()) return outside(false);
  // The interval [t_k, t_k+1] holding t.
  const std::size_t k = std::min<std::size_t>(
      std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1, times_.size() - 2);
  const double s = (t - times_[k]) / (times_[k + 1] - times_[k]);
  return values_[k] + s * (values_[k + 1] - values_[k]);
}

Vector GroundMotion::integral(double t0, double t1) const {
  if (kind_ == Kind::harmonic) {
    const double p = std::max(t0, start_), q = std::min(t1, end_);
    if (!(p < q)) return Vector::Zero();
    // A/w (cos(w (p - s)) - cos(w (q - s))), written without the cancellation of the
    // difference of two cosines of nearby arguments.
    const double w = 2 * M_PI * frequency_;
    return amplitude_ *
           (2 / w * std::sin(w * (0.5 * (p + q) - start_)) * std::sin(0.5 * w * (q - p)));
  }
  Vector total = Vector::Zero();
  const double first = times_.front(), last = times_.back();
  if (t0 < first) total += outside(true) * (std::min(t1, first) - t0);
  if (t1 > last) total += outside(false) * (t1 - std::max(t0, last));
  std::size_t k =
      t0 <= first ? 0 : std::upper_bound(times_.begin(), times_.end(), t0) - times_.begin() - 1;
  for (; k + 1 < times_.size() && times_[k] < t1; ++k) {
    const double a = std::max(t0, times_[k]), b = std::min(t1, times_[k + 1]);
    if (!(a < b)) continue;
    const double length = times_[k + 1] - times_[k];
    const Vector slope = (values_[k + 1] - values_[k]) / length;
    // The trapezoid of the linear piece, from its value at the middle of [a, b].
    total += (b - a) * (values_[k] + (0.5 * (a + b) - times_[k]) * slope);
  }
  return total;
}

Vector GroundMotion::meanOver(double t0, double t1) const {
  if (!(t1 > t0)) return at(t0);
  return integral(t0, t1) / (t1 - t0);
}

double GroundMotion::maxStep(double t) const {
  if (kind_ == Kind::harmonic) {
    const double resolution = 1 / (stepsPerPeriod * frequency_);
    if (t >= end_ || end_ == start_) return infinity;
    return t < start_ ? std::max(start_ - t, resolution) : resolution;
  }
  // Walk the intervals from the one holding t: a step may touch an interval only when it
  // is not longer than the interval; otherwise it ends where the interval begins.
  double limit = infinity;
  std::size_t k = t < times_.front()
                      ? 0
                      : std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
  for (; k + 1 < times_.size(); ++k) {
    const double begin = times_[k], length = times_[k + 1] - times_[k];
    if (begin >= t + limit) break;  // not reached by a step of the current limit
    if (length < limit) limit = std::max(begin - t, length);
  }
  return limit;
}

double GroundMotion::shortestStep() const {
  if (kind_ == Kind::harmonic) return end_ > start_ ? 1 / (stepsPerPeriod * frequency_) : infinity;
  double shortest = infinity;
  for (std::size_t k = 0; k + 1 < times_.size(); ++k)
    shortest = std::min(shortest, times_[k + 1] - times_[k]);
  return shortest;
}

double GroundMotion::maxMagnitude() const {
  if (kind_ == Kind::harmonic) return amplitude_.stableNorm();
  double largest = 0.0;
  for (const Vector& a : values_) largest = std::max(largest, a.stableNorm());
  return largest;
}

std::string GroundMotion::describe() const {
  if (kind_ == Kind::harmonic)
    return "harmonic, |A| = " + number(amplitude_.norm()) + " m/s^2, f = " + number(frequency_) +
           " Hz, t in [" + number(start_) + ", " + number(end_) + "] s";
  return "table of " + std::to_string(times_.size()) + " rows, t in [" + number(times_.front()) +
         ", " + number(times_.back()) + "] s, " +
         (outOfBounds_ == OutOfBounds::clamp ? "clamped" : "zero") + " outside";
}

}  // namespace pfem
