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

  // Whether a run at `time` has steps left: before endTime, with a margin far below any
  // step so that a step landing on endTime ends the run despite round-off.
  bool running(double time) const { return time < endTime * (1 - 1e-12); }

  // Reads and checks (unknown keys, endTime > startTime, deltaT > 0, writeInterval > 0,
  // precision in [1, 17]); InputError on any problem. `dict` must outlive the result.
  static ControlDict read(const Dictionary& dict);
};

// The time folder a run starts from, as startFrom says; InputError naming the folder
// when it does not exist.
std::filesystem::path startTimeFolder(const std::filesystem::path& caseDir,
                                      const ControlDict& control);

}  // namespace pfem
