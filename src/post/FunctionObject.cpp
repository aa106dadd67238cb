#include "post/FunctionObject.hpp"

#include <algorithm>
#include <cstdio>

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

std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(
    const Dictionary* functions, const FunctionContext& context,
    const std::vector<std::string>& onlyTypes) {
  std::vector<std::unique_ptr<FunctionObject>> result;
  if (!functions) return result;
  for (const std::string& name : functions->keys()) {
    const Dictionary& dict = functions->subDict(name);
    const Factory make = functionTypes().select(dict, "type");  // checks every type
    if (!onlyTypes.empty() && std::find(onlyTypes.begin(), onlyTypes.end(),
                                        dict.get<std::string>("type")) == onlyTypes.end())
      continue;
    result.push_back(make(name, dict, context));
  }
  return result;
}

std::string FunctionObjectList::execute(const CaseState& state) {
  std::string progress;
  for (const auto& f : functions_) {
    f->execute(state);
    const std::string p = f->progress();
    if (!p.empty()) progress += "  " + p;
  }
  return progress;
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
