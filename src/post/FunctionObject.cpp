#include "post/FunctionObject.hpp"

#include <algorithm>
#include <cstdio>

#include "core/Stopwatch.hpp"
#include "io/NameTable.hpp"
#include "post/CentreOfMass.hpp"
#include "post/FrontPosition.hpp"
#include "post/ImpactForce.hpp"
#include "post/MassInRegion.hpp"
#include "post/Runup.hpp"
#include "post/SurfaceElevation.hpp"
#include "post/VelocityProfile.hpp"

namespace pfem {

namespace {

using Factory = std::unique_ptr<FunctionObject> (*)(const std::string& name, const Dictionary&,
                                                    const FunctionContext&);

template <class Function>
std::unique_ptr<FunctionObject> make(const std::string& name, const Dictionary& dict,
                                     const FunctionContext& context) {
  return std::make_unique<Function>(name, dict, context);
}

// Every function a case can ask for, by its `type`.
const NameTable<Factory>& functionTypes() {
  static const NameTable<Factory> table("type", {{"frontPosition", &make<FrontPosition>},
                                                 {"centreOfMass", &make<CentreOfMass>},
                                                 {"impactForce", &make<ImpactForce>},
                                                 {"massInRegion", &make<MassInRegion>},
                                                 {"runup", &make<Runup>},
                                                 {"surfaceElevation", &make<SurfaceElevation>},
                                                 {"velocityProfile", &make<VelocityProfile>}});
  return table;
}

}  // namespace

std::optional<BoundingBox> caseExtent(const Nodes& nodes) {
  if (nodes.size() == 0) return std::nullopt;
  return boundingBox(nodes.x);
}

std::string describeExtent(const BoundingBox& extent) {
  char text[160];
  std::snprintf(text, sizeof text, "x from %g to %g m, y from %g to %g m", extent.min.x(),
                extent.max.x(), extent.min.y(), extent.max.y());
  return text;
}

namespace {
// The functions' names (their keys) with the functions made of them.
std::vector<std::pair<std::string, std::unique_ptr<FunctionObject>>> makeNamedFunctionObjects(
    const Dictionary* functions, const FunctionContext& context,
    const std::vector<std::string>& onlyTypes) {
  std::vector<std::pair<std::string, std::unique_ptr<FunctionObject>>> result;
  if (!functions) return result;
  for (const std::string& name : functions->keys()) {
    const Dictionary& dict = functions->subDict(name);
    const Factory make = functionTypes().select(dict, "type");  // checks every type
    if (!onlyTypes.empty() && std::find(onlyTypes.begin(), onlyTypes.end(),
                                        dict.get<std::string>("type")) == onlyTypes.end())
      continue;
    result.emplace_back(name, make(name, dict, context));
  }
  return result;
}
}  // namespace

std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(
    const Dictionary* functions, const FunctionContext& context,
    const std::vector<std::string>& onlyTypes) {
  std::vector<std::unique_ptr<FunctionObject>> result;
  for (auto& named : makeNamedFunctionObjects(functions, context, onlyTypes))
    result.push_back(std::move(named.second));
  return result;
}

FunctionObjectList::FunctionObjectList(const Dictionary* functions, const FunctionContext& context,
                                       const std::vector<std::string>& onlyTypes) {
  for (auto& named : makeNamedFunctionObjects(functions, context, onlyTypes)) {
    names_.push_back(named.first);
    functions_.push_back(std::move(named.second));
  }
  seconds_.assign(functions_.size(), 0.0);
}

std::string FunctionObjectList::execute(const CaseState& state) {
  std::string progress;
  for (std::size_t k = 0; k < functions_.size(); ++k) {
    const Stopwatch clock;
    functions_[k]->execute(state);
    seconds_[k] += clock.seconds();
    const std::string p = functions_[k]->progress();
    if (!p.empty()) progress += "  " + p;
  }
  return progress;
}

std::string FunctionObjectList::timing() const {
  std::string text;
  char entry[160];
  for (std::size_t k = 0; k < functions_.size(); ++k) {
    std::snprintf(entry, sizeof entry, "%s%s %.3f s", k ? ", " : "", names_[k].c_str(),
                  seconds_[k]);
    text += entry;
  }
  return text;
}

double FunctionObjectList::seconds() const {
  double sum = 0.0;
  for (const double s : seconds_) sum += s;
  return sum;
}

void FunctionObjectList::flush() const {
  for (const auto& f : functions_) f->flush();
}

std::string FunctionObjectList::summary() const {
  std::string text;
  for (const auto& f : functions_)
    if (const std::string s = f->summary(); !s.empty()) text += s + "\n";
  return text;
}

}  // namespace pfem
