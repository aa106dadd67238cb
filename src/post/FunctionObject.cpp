#include "post/FunctionObject.hpp"

#include "post/CentreOfMass.hpp"
#include "post/FrontPosition.hpp"

namespace pfem {

std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(const Dictionary* functions,
                                                                 const FunctionContext& context) {
  std::vector<std::unique_ptr<FunctionObject>> result;
  if (!functions) return result;
  const std::vector<std::string> types{"frontPosition", "centreOfMass"};
  for (const std::string& name : functions->keys()) {
    const Dictionary& dict = functions->subDict(name);
    const std::string type = dict.get<std::string>("type");
    if (type == "frontPosition") {
      result.push_back(std::make_unique<FrontPosition>(name, dict, context));
    } else if (type == "centreOfMass") {
      result.push_back(std::make_unique<CentreOfMass>(name, dict, context));
    } else {
      std::string known;
      for (const auto& t : types) known += (known.empty() ? "" : ", ") + t;
      const std::string nearest = nearestKey(type, types);
      dict.error("type", "unknown function type '" + type + "'" +
                             (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)") +
                             "; known types: " + known);
    }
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

}  // namespace pfem
