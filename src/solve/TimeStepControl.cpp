#include "solve/TimeStepControl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/InputError.hpp"

namespace pfem {

double courantNumber(const Nodes& nodes, double dt) {
  double co = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (!nodes.isWall(i)) co = std::max(co, nodes.u[i].norm() * dt / nodes.h[i]);
  return co;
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
    : control_(control), limits_(limits), previous_(previousDeltaT) {
  auto refuse = [&](const std::string& key, double value, const std::string& why) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "%s %g is below minDeltaT %g (system/pfemSolution, timeStepping/minDeltaT): %s",
                  key.c_str(), value, limits.minDeltaT, why.c_str());
    if (control.dict) control.dict->error(key, text);
    throw InputError(std::string("controlDict: ") + text);
  };
  if (control.deltaT < limits.minDeltaT)
    refuse("deltaT", control.deltaT,
           control.adjustTimeStep ? "the first step would be shorter than any step may be"
                                  : "every step would be shorter than any step may be");
  if (control.adjustTimeStep && control.maxDeltaT < limits.minDeltaT)
    refuse("maxDeltaT", control.maxDeltaT, "no step could be both");
  if (control.writeControl == WriteControl::adjustableRunTime &&
      control.writeInterval < limits.minDeltaT)
    refuse("writeInterval", control.writeInterval,
           "with writeControl adjustableRunTime the steps are shortened to land on each write "
           "time");
}

double TimeStepControl::propose(const Nodes& nodes, double time, const WriteSchedule& writes,
                                double maxStep) {
  double dt = control_.deltaT;
  proposedFrom_ = previous_;
  if (control_.adjustTimeStep) {
    double courantLimit = control_.maxDeltaT;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double speed = nodes.u[i].norm();
      if (!nodes.isWall(i) && speed > 0)
        courantLimit = std::min(courantLimit, control_.maxCo * nodes.h[i] / speed);
    }
    dt = std::min({courantLimit, control_.maxDeltaT, maxStep});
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

namespace {
const std::string deltaTKey = "deltaT";
}  // namespace

void TimeStepControl::restore(const CaseState& state) {
  const auto saved = state.solverState.find(deltaTKey);
  previous_ = saved != state.solverState.end() ? saved->second : 0;
}

void TimeStepControl::save(CaseState& state) const { state.solverState[deltaTKey] = unclipped_; }

bool TimeStepControl::halve() {
  current_ *= 0.5;
  landing_ = -1.0;
  unclipped_ = current_;
  previous_ = current_;
  return current_ >= limits_.minDeltaT;
}

}  // namespace pfem
