#pragma once
// The acceleration of the ground a(t) (constant/groundMotion; doc/theory.md, "Body force"):
// a record that shakes the whole scene. The solver works in the frame of the ground, where
// the walls stay fixed and the record enters as the body force b = g - a(t) (BodyForce).
//
//   type table;  values ((0 0 0) (0.5 2.0 0) (1.0 0 0));   // rows t ax ay [s, m/s^2]
//   type table;  file "accel.dat";     // rows "t ax ay", '#' comments (io/TableFile.hpp)
//   type harmonic;  amplitude (2 0);  frequency 1.5;  start 0.5;  duration 2;
//
// A table is linear between its rows; outside them it keeps its first and last value
// (`outOfBounds clamp`, the default, as OpenFOAM's Function1 table does) or is zero
// (`outOfBounds zero`: a record of a quake, before and after which the ground is at rest).
// A relative `file` is taken from the folder of the dictionary (constant/), as #include is.
// A harmonic record is a = A sin(2 pi f (t - start)) for start <= t <= start + duration,
// zero outside; start defaults to 0 and duration to for ever. amplitude [0 1 -2 0 0 0 0],
// frequency [0 0 -1 0 0 0 0], start and duration [0 0 1 0 0 0 0] may carry dimensions,
// which are then checked.
//
// The time step sees the record through meanOver (the step's body force is the mean of b
// over the step, so that the ground's velocity change over any number of steps is the
// record's exactly) and maxStep (no step longer than the record's own resolution).
#include <limits>
#include <string>
#include <vector>

#include "core/Vector.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

class GroundMotion {
 public:
  enum class OutOfBounds { clamp, zero };

  // A harmonic record's steps: at most this fraction of its period (see maxStep).
  static constexpr double stepsPerPeriod = 20;

  // times strictly increasing, at least two (std::invalid_argument otherwise).
  static GroundMotion table(std::vector<double> times, std::vector<Vector> values,
                            OutOfBounds outside = OutOfBounds::clamp);
  // frequency > 0, duration >= 0 (infinity: for ever); std::invalid_argument otherwise.
  static GroundMotion harmonic(const Vector& amplitude, double frequency, double start = 0.0,
                               double duration = std::numeric_limits<double>::infinity());
  // From constant/groundMotion: InputError at the file, line and key of any problem (for a
  // data file, at its line).
  static GroundMotion read(const Dictionary& dict);

  // a at time t [m/s^2].
  Vector at(double t) const;
  // The mean of a over [t0, t1] (exact for the piecewise-linear table and the sine);
  // at(t0) when t1 <= t0.
  Vector meanOver(double t0, double t1) const;
  // The longest step from t that resolves the record: no step touches a table interval
  // shorter than itself (so a step spans at most two intervals and each row shapes the
  // steps around it), and none touching the shaking of a harmonic record is longer than
  // period / stepsPerPeriod. Infinity where the record is constant (a clamped table's ends,
  // after a harmonic record). The step may end before what it would touch instead.
  double maxStep(double t) const;
  // The shortest maxStep at any time: the shortest table interval, period / stepsPerPeriod.
  double shortestStep() const;
  // The largest |a| at any time.
  double maxMagnitude() const;
  // What it is, for the log: "table of 3 rows, t in [0, 1] s, clamped outside".
  std::string describe() const;
  bool isTable() const { return kind_ == Kind::table; }
  // The dictionary it was read from ("" when built in code), for messages.
  const std::string& source() const { return source_; }

 private:
  enum class Kind { table, harmonic };
  GroundMotion() = default;
  Vector integral(double t0, double t1) const;  // of a over [t0, t1], t0 < t1
  Vector outside(bool before) const;

  Kind kind_ = Kind::table;
  // table
  std::vector<double> times_;
  std::vector<Vector> values_;
  OutOfBounds outOfBounds_ = OutOfBounds::clamp;
  // harmonic
  Vector amplitude_ = Vector::Zero();
  double frequency_ = 0.0, start_ = 0.0, end_ = 0.0;
  std::string source_;
};

}  // namespace pfem
