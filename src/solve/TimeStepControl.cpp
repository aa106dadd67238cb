#include "solve/TimeStepControl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfem {

double courantNumber(const Nodes& nodes, double dt) {
  double co = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (!nodes.isWall(i)) co = std::max(co, nodes.u[i].norm() * dt / nodes.h[i]);
  return co;
}

double areaStepLimit(const Nodes& nodes, const std::vector<Triangle>& triangles,
                     double minAreaRatio) {
  double limit = std::numeric_limits<double>::infinity();
  if (!(minAreaRatio > 0)) return limit;
  auto cross = [](const Vector& a, const Vector& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (const Triangle& t : triangles) {
    const Vector e1 = nodes.x[t[1]] - nodes.x[t[0]], e2 = nodes.x[t[2]] - nodes.x[t[0]];
    const Vector w1 = nodes.u[t[1]] - nodes.u[t[0]], w2 = nodes.u[t[2]] - nodes.u[t[0]];
    // 2 A(s) = c0 + c1 s + c2 s^2; the first s > 0 where it reaches minAreaRatio c0.
    const double c0 = cross(e1, e2), c1 = cross(e1, w2) + cross(w1, e2), c2 = cross(w1, w2);
    if (!(c0 > 0)) continue;                     // not the solver's business here
    const double c = (1.0 - minAreaRatio) * c0;  // c2 s^2 + c1 s + c = 0, c > 0
    double root = std::numeric_limits<double>::infinity();
    if (c2 == 0) {
      if (c1 < 0) root = -c / c1;
    } else {
      const double discriminant = c1 * c1 - 4 * c2 * c;
      if (discriminant >= 0) {
        // The roots' product c/c2 and sum -c1/c2: with c2 < 0 one root is positive; with
        // c2 > 0 both have the sign of -c1. q avoids cancellation.
        const double q = -0.5 * (c1 + std::copysign(std::sqrt(discriminant), c1));
        const double r1 = q / c2, r2 = q != 0 ? c / q : root;
        for (double r : {r1, r2})
          if (r > 0) root = std::min(root, r);
      }
    }
    limit = std::min(limit, root);
  }
  return limit;
}

namespace {
// Relative tolerance for "this time is that write time": far below any step size.
constexpr double timeTolerance = 1e-9;

bool reached(double time, double target, double interval) {
  return time >= target - timeTolerance * interval;
}
}  // namespace

WriteSchedule::WriteSchedule(const ControlDict& control, double startTime,
                             std::int64_t /*startIndex*/)
    : control_(control) {
  const double w = control.writeInterval;
  // The first multiple of writeInterval strictly after the start time.
  double k = std::floor(startTime / w + timeTolerance) + 1.0;
  nextTime_ = k * w;
}

bool WriteSchedule::stepEnded(double time, std::int64_t timeIndex) {
  if (control_.writeControl == WriteControl::timeStep)
    return timeIndex % std::int64_t(std::llround(control_.writeInterval)) == 0;
  if (!reached(time, nextTime_, control_.writeInterval)) return false;
  const double w = control_.writeInterval;
  nextTime_ = (std::floor(time / w + timeTolerance) + 1.0) * w;
  return true;
}

TimeStepControl::TimeStepControl(const ControlDict& control, const TimeStepControls& limits,
                                 double previousDeltaT)
    : control_(control), limits_(limits), previous_(previousDeltaT) {}

double TimeStepControl::propose(const Nodes& nodes, const std::vector<Triangle>& triangles,
                                double time, const WriteSchedule& writes) {
  double dt = control_.deltaT;
  if (control_.adjustTimeStep) {
    double courantLimit = control_.maxDeltaT;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double speed = nodes.u[i].norm();
      if (!nodes.isWall(i) && speed > 0)
        courantLimit = std::min(courantLimit, control_.maxCo * nodes.h[i] / speed);
    }
    dt = std::min(
        {courantLimit, control_.maxDeltaT, areaStepLimit(nodes, triangles, limits_.minAreaRatio)});
    if (previous_ > 0)
      dt = std::min(dt, limits_.maxIncrease * previous_);
    else
      dt = std::min(dt, control_.deltaT);  // a fresh start begins with deltaT
  }
  unclipped_ = dt;
  previous_ = dt;
  auto landOn = [&](double target) {
    const double remaining = target - time;
    if (remaining <= 0 || landing_ >= 0) return;  // an earlier target already decided
    if (dt >= remaining * (1 - timeTolerance) || remaining - dt < 0.01 * dt) {
      dt = remaining;
      landing_ = target;
    }
    // Two nearly equal steps rather than one full step and a sliver.
    else if (remaining < 2 * dt)
      dt = 0.5 * remaining;
  };
  landing_ = -1.0;
  if (writes.adjustsSteps()) landOn(writes.nextWriteTime());
  landOn(control_.endTime);
  current_ = dt;
  return dt;
}

bool TimeStepControl::halve() {
  current_ *= 0.5;
  landing_ = -1.0;
  unclipped_ = current_;
  previous_ = current_;
  return current_ >= limits_.minDeltaT;
}

}  // namespace pfem
