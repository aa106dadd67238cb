#include "io/Time.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>
#include <vector>

#include "io/CaseFiles.hpp"
#include "io/NameTable.hpp"
#include "io/TimeNames.hpp"

namespace pfem {

namespace {

// Shortest text that reads back to the same double ("0.1", not "0.10000000000000001").
std::string numberText(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// The word at `key` (one of `valid`), or `fallback` when the key is absent.
std::string readWord(const Dictionary& dict, const std::string& key,
                     const std::vector<std::string>& valid, const std::string& fallback,
                     const std::string& why = "") {
  std::vector<std::pair<std::string, bool>> entries;
  for (const std::string& word : valid) entries.emplace_back(word, true);
  const NameTable<bool> table(key, entries);
  const Entry* entry = dict.findEntry(key);
  if (!entry) return fallback;
  const std::string word = entry->as<std::string>();
  if (!table.find(word)) entry->error(table.unknownMessage(word, why));
  return word;
}

template <class Enum>
Enum readEnum(const Dictionary& dict, const std::string& key,
              const std::vector<std::pair<std::string, Enum>>& choices, Enum fallback) {
  const NameTable<Enum> table(key, choices);
  const Entry* entry = dict.findEntry(key);
  return entry ? table.select(*entry, entry->as<std::string>()) : fallback;
}

double positive(const Dictionary& dict, const std::string& key, double value) {
  if (!(value > 0.0)) dict.error(key, key + " must be > 0, found " + numberText(value));
  return value;
}

}  // namespace

ControlDict ControlDict::read(const Dictionary& dict) {
  dict.checkKeys({"FoamFile",         "application", "startFrom",     "startTime",
                  "stopAt",           "endTime",     "deltaT",        "writeControl",
                  "writeInterval",    "purgeWrite",  "writeFormat",   "writePrecision",
                  "writeCompression", "timeFormat",  "timePrecision", "runTimeModifiable",
                  "adjustTimeStep",   "maxCo",       "maxDeltaT",     "functions"});
  ControlDict control;
  control.application = dict.getOrDefault<std::string>("application", "");
  control.startFrom = readEnum<StartFrom>(dict, "startFrom",
                                          {{"firstTime", StartFrom::firstTime},
                                           {"startTime", StartFrom::startTime},
                                           {"latestTime", StartFrom::latestTime}},
                                          StartFrom::startTime);
  // As in OpenFOAM, startTime is required only when the run starts from it.
  control.startTime = control.startFrom == StartFrom::startTime
                          ? dict.get<double>("startTime")
                          : dict.getOrDefault<double>("startTime", 0.0);
  readWord(dict, "stopAt", {"endTime"}, "endTime", " (pfemFoam always runs to endTime)");
  control.endTime = dict.get<double>("endTime");
  if (!(control.endTime > control.startTime))
    dict.error("endTime", "endTime " + numberText(control.endTime) + " is not after startTime " +
                              numberText(control.startTime));
  control.deltaT = positive(dict, "deltaT", dict.get<double>("deltaT"));
  // A step or write interval so short that the time cannot advance by it, or the run could
  // not end: refused before the run starts instead of running for ever.
  const double timeScale = std::max({std::abs(control.startTime), std::abs(control.endTime),
                                     control.endTime - control.startTime});
  const double shortest = ControlDict::shortestStepFraction * timeScale;
  auto notTooShort = [&](const std::string& key, double value) {
    if (value < shortest)
      dict.error(key, key + " " + numberText(value) + " is below " + numberText(shortest) +
                          ", 1e-12 of the run's time scale (startTime " +
                          numberText(control.startTime) + ", endTime " +
                          numberText(control.endTime) +
                          "): the time cannot advance by it, or the run would need more "
                          "than 10^12 steps");
    return value;
  };
  notTooShort("deltaT", control.deltaT);

  control.writeControl =
      readEnum<WriteControl>(dict, "writeControl",
                             {{"timeStep", WriteControl::timeStep},
                              {"runTime", WriteControl::runTime},
                              {"adjustableRunTime", WriteControl::adjustableRunTime}},
                             WriteControl::timeStep);
  control.writeInterval = positive(dict, "writeInterval", dict.get<double>("writeInterval"));
  if (control.writeControl != WriteControl::timeStep)
    notTooShort("writeInterval", control.writeInterval);
  if (control.writeControl == WriteControl::timeStep &&
      control.writeInterval != std::floor(control.writeInterval))
    dict.error("writeInterval",
               "with writeControl timeStep, writeInterval counts time steps: "
               "expected a whole number, found " +
                   numberText(control.writeInterval));

  if (const int purgeWrite = dict.getOrDefault<int>("purgeWrite", 0); purgeWrite != 0)
    dict.error("purgeWrite", "purgeWrite " + std::to_string(purgeWrite) +
                                 " is not supported: pfemFoam never deletes time folders; the "
                                 "only valid value is 0");
  // Accepted for OpenFOAM compatibility and ignored: time folders are always VTK XML,
  // binary and compressed (io/CaseFiles.hpp).
  readWord(dict, "writeFormat", {"ascii", "binary"}, "binary");
  if (const int writePrecision = dict.getOrDefault<int>("writePrecision", 6);
      writePrecision < 1 || writePrecision > 17)
    dict.error("writePrecision",
               "writePrecision must be in [1, 17], found " + std::to_string(writePrecision));
  readWord(dict, "writeCompression",
           {"on", "off", "yes", "no", "true", "false", "compressed", "uncompressed"}, "off");
  readWord(dict, "timeFormat", {"general"}, "general");
  control.timePrecision = dict.getOrDefault<int>("timePrecision", 6);
  if (control.timePrecision < 1 || control.timePrecision > 17)
    dict.error("timePrecision",
               "timePrecision must be in [1, 17], found " + std::to_string(control.timePrecision));
  dict.getOrDefault<bool>("runTimeModifiable", false);  // checked, then ignored

  control.adjustTimeStep = dict.getOrDefault<bool>("adjustTimeStep", false);
  control.maxCo = positive(dict, "maxCo", dict.getOrDefault<double>("maxCo", control.maxCo));
  if (control.maxCo < ControlDict::smallestMaxCo)
    dict.error("maxCo", "maxCo " + numberText(control.maxCo) + " is below " +
                            numberText(ControlDict::smallestMaxCo) +
                            ": a million steps would move a particle by less than its spacing");
  control.maxDeltaT =
      positive(dict, "maxDeltaT", dict.getOrDefault<double>("maxDeltaT", control.maxDeltaT));
  notTooShort("maxDeltaT", control.maxDeltaT);
  control.functions = dict.findDict("functions");
  control.dict = &dict;
  return control;
}

std::filesystem::path startTimeFolder(const std::filesystem::path& caseDir,
                                      const ControlDict& control) {
  const std::vector<TimeFolder> folders = listTimeFolders(caseDir);
  std::string present;
  for (const TimeFolder& folder : folders)
    present.append(present.empty() ? "" : ", ").append(folder.name);
  if (present.empty()) present = "none";
  const std::string inCase =
      " in the case '" + caseDir.string() + "' (time folders: " + present + ")";

  switch (control.startFrom) {
    case StartFrom::firstTime:
      if (folders.empty())
        throw InputError("startFrom firstTime: there is no time folder" + inCase);
      return folders.front().path;
    case StartFrom::startTime: {
      // A name written with timePrecision p significant digits is within half a unit of
      // its last digit of the value, i.e. a relative 0.5*10^(1-p).
      const double tolerance = 0.5 * std::pow(10.0, 1 - control.timePrecision) + 1e-12;
      const double wanted = control.startTime;
      const TimeFolder* best = nullptr;
      for (const TimeFolder& folder : folders) {
        const double difference = std::abs(folder.value - wanted);
        if (difference > tolerance * std::max(std::abs(folder.value), std::abs(wanted))) continue;
        if (!best || difference < std::abs(best->value - wanted)) best = &folder;
      }
      if (!best)
        throw InputError("startFrom startTime: there is no time folder '" +
                         timeName(wanted, control.timePrecision) + "' for startTime " +
                         numberText(wanted) + inCase);
      return best->path;
    }
    case StartFrom::latestTime:
      for (auto it = folders.rbegin(); it != folders.rend(); ++it) {
        std::error_code error;
        if (std::filesystem::is_regular_file(it->path / timeFolderFileName, error)) return it->path;
      }
      throw InputError(std::string("startFrom latestTime: there is no complete time folder (one "
                                   "holding ") +
                       timeFolderFileName + ")" + inCase);
  }
  throw InputError("startTimeFolder: unknown startFrom");
}

}  // namespace pfem
