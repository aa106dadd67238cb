#pragma once
// Time step size (doc/theory.md, "Time step") and write times.
#include <cstdint>
#include <limits>

#include "core/CaseState.hpp"
#include "io/Time.hpp"
#include "solve/PfemSolutionControls.hpp"

namespace pfem {

// Courant number of a step: max over particles of |u| dt / h.
double courantNumber(const Nodes& nodes, double dt);

// When to write: writeControl timeStep (every writeInterval steps), runTime (at the first
// step ending at or after each multiple of writeInterval) or adjustableRunTime (steps are
// shortened to end exactly on those multiples).
class WriteSchedule {
 public:
  WriteSchedule(const ControlDict& control, double startTime, std::int64_t startIndex);
  // The next write time after `time` (multiples of writeInterval), for the run-time modes.
  double nextWriteTime() const { return nextTime_; }
  // Called after each step; true if this step's end is a write time (it then advances).
  bool stepEnded(double time, std::int64_t timeIndex);
  bool adjustsSteps() const { return control_.writeControl == WriteControl::adjustableRunTime; }

 private:
  const ControlDict& control_;
  double nextTime_;
};

class TimeStepControl {
 public:
  // previousDeltaT: the last unclipped step of the run being continued (0 at a fresh start;
  // restore() takes it from a time folder). InputError (at the controlDict key when it was
  // read from one) for limits that leave no step to take: deltaT below minDeltaT, maxDeltaT
  // below it when the step adjusts, a writeInterval below it with adjustableRunTime (every
  // step would be shortened to it).
  TimeStepControl(const ControlDict& control, const TimeStepControls& limits,
                  double previousDeltaT = 0);

  // Restart state: the last unclipped step, so that a restarted run grows its step from
  // where the straight run stood. restore() leaves a fresh start when the folder has none.
  void restore(const CaseState& state);
  void save(CaseState& state) const;

  // The step to take from `time`: controlDict deltaT when adjustTimeStep is off; otherwise
  // min(maxCo h/|u|, maxDeltaT, maxStep, maxIncrease * previous), maxStep the body force's
  // (the ground motion's resolution, BodyForce::maxStep). Then shortened so that the run
  // lands exactly on endTime and (adjustableRunTime) on the next write time; a step that
  // would leave a sliver shorter than 1% of itself before such a time is stretched to it.
  double propose(const Nodes& nodes, double time, const WriteSchedule& writes,
                 double maxStep = std::numeric_limits<double>::infinity());
  bool adjusts() const { return control_.adjustTimeStep; }

  // The step just failed: halve it. False when the result is below minDeltaT.
  bool halve();
  // The run stops before the step it could not take: what save() writes from now on is the
  // step the state came with (the previous step, unclipped), not the halved one below
  // minDeltaT, so that a restart from the last good state (after lowering maxCo, say)
  // starts as the run did at that time instead of failing at once.
  void abandonStep() { unclipped_ = previous_ = proposedFrom_; }

  double current() const { return current_; }
  // The time the proposed step ends on exactly (a write or end time), or a negative
  // number when it ends elsewhere: the caller sets the time to it, free of round-off.
  double landingTime() const { return landing_; }
  // The time at the end of the current step taken from `time`: the landing time when there
  // is one, else time + current().
  double stepEnd(double time) const { return landing_ >= 0 ? landing_ : time + current_; }
  // The step before clipping to write/end times: saved in time folders for restart.
  double unclipped() const { return unclipped_; }
  double minDeltaT() const { return limits_.minDeltaT; }

 private:
  const ControlDict& control_;
  TimeStepControls limits_;
  double previous_;
  double current_ = 0.0;
  double unclipped_ = 0.0;
  double proposedFrom_ = 0;  // previous_ when the step being taken was proposed
  double landing_ = -1.0;
};

}  // namespace pfem
