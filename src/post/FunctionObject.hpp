#pragma once
// Post-processing that the solver runs after every step (controlDict `functions { }`) and
// that the stand-alone utilities run over time folders: the same code for both.
//
//   functions
//   {
//       front { type frontPosition; material water; direction (1 0); origin (0 0); }
//   }
//
// Each function writes postProcessing/<name>/<startTime>/<file>.dat.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "geometry/Polygon.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

struct FunctionContext {
  std::filesystem::path caseDir;
  std::string startTimeName;               // names the postProcessing sub-folder
  std::vector<std::string> materialNames;  // of the case
  std::vector<std::string> patchNames;     // of the case (the walls)
  // The box the case's walls and particles span at the start (caseExtent): a gauge or a
  // run-up region outside it can never see the flow, so it is refused as a typing mistake.
  // Unset: not checked.
  std::optional<BoundingBox> extent;
};

// The bounding box of every node (walls and particles); unset when there are none.
std::optional<BoundingBox> caseExtent(const Nodes& nodes);

// "x from -600 to 2042 m, y from -122 to 600 m": the extent, for error messages.
std::string describeExtent(const BoundingBox& extent);

class FunctionObject {
 public:
  virtual ~FunctionObject() = default;
  virtual void execute(const CaseState& state) = 0;  // after each step
  virtual void flush() const = 0;                    // at write times and at the end
  // One short "name value" for the progress line, or "" for none.
  virtual std::string progress() const { return ""; }
  // What a user reads at the end of a run (a maximum and its time, say), or "" for none.
  virtual std::string summary() const { return ""; }
};

// The index of the function's `material` among the case's phases; InputError listing the
// phases when it is unknown.
int functionMaterial(const Dictionary& dict, const FunctionContext& context);

// Builds every function of a `functions` dictionary (nullptr: none), or only those whose
// type is one of `onlyTypes` when it is not empty. InputError for an unknown type (listing
// the known ones) or a bad entry.
std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(
    const Dictionary* functions, const FunctionContext& context,
    const std::vector<std::string>& onlyTypes = {});

// The functions of a case, run together: what the time loop calls after each step.
class FunctionObjectList {
 public:
  // See makeFunctionObjects.
  FunctionObjectList(const Dictionary* functions, const FunctionContext& context,
                     const std::vector<std::string>& onlyTypes = {});

  // Runs each function on `state`; returns their progress, "  name value" each.
  std::string execute(const CaseState& state);
  void flush() const;
  // The functions' summaries, one line each ("name: ...").
  std::string summary() const;
  // What each function's execute() took over the run, in wall-clock seconds: "name 0.123 s"
  // joined by ", " ("" without functions). So a user sees what a function object costs.
  std::string timing() const;
  double seconds() const;  // all of them
  std::size_t size() const { return functions_.size(); }

 private:
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<FunctionObject>> functions_;
  std::vector<double> seconds_;
};

}  // namespace pfem
