#pragma once
// system/controlDict: start, end, time step and when to write. Mirrors OpenFOAM's keys.
#include <filesystem>
#include <string>

#include "io/Dictionary.hpp"

namespace pfem {

enum class StartFrom { firstTime, startTime, latestTime };
enum class WriteControl { timeStep, runTime, adjustableRunTime };

struct ControlDict {
  std::string application;  // optional
  StartFrom startFrom = StartFrom::startTime;
  double startTime = 0.0;
  double endTime = 0.0;
  double deltaT = 0.0;
  WriteControl writeControl = WriteControl::timeStep;
  double writeInterval = 1.0;  // steps for timeStep, seconds otherwise
  int timePrecision = 6;
  bool adjustTimeStep = false;
  double maxCo = 0.5;
  double maxDeltaT = 1e300;
  const Dictionary* functions = nullptr;  // the functions { } sub-dictionary, if any
  const Dictionary* dict = nullptr;       // what it was read from, for messages (or none)

  // No time step or write interval below this fraction of the run's time scale
  // max(|startTime|, |endTime|, endTime - startTime): time + dt would round to time, or the
  // run need more than 10^12 steps.
  static constexpr double shortestStepFraction = 1e-12;
  // No maxCo below this: a million steps for a particle to move by its spacing.
  static constexpr double smallestMaxCo = 1e-6;

  // Whether a run at `time` has steps left: before endTime, with a margin far below any
  // step so that a step landing on endTime ends the run despite round-off.
  bool running(double time) const { return time < endTime * (1 - 1e-12); }

  // Reads and checks (unknown keys, endTime > startTime, deltaT > 0, writeInterval > 0,
  // precision in [1, 17], deltaT, maxDeltaT and a writeInterval in seconds not below
  // shortestStepFraction of the run's time scale, maxCo not below smallestMaxCo); InputError
  // on any problem. `dict` must outlive the result.
  static ControlDict read(const Dictionary& dict);
};

// The time folder a run starts from, as startFrom says; InputError naming the folder
// when it does not exist.
std::filesystem::path startTimeFolder(const std::filesystem::path& caseDir,
                                      const ControlDict& control);

}  // namespace pfem
