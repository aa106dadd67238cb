#include "post/FunctionObject.hpp"

#include "post/CentreOfMass.hpp"
#include "post/FrontPosition.hpp"
#include "post/Runup.hpp"
#include "post/SurfaceElevation.hpp"

namespace pfem {

std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(const Dictionary* functions,
                                                                 const FunctionContext& context) {
  std::vector<std::unique_ptr<FunctionObject>> result;
  if (!functions) return result;
  const std::vector<std::string> types{"frontPosition", "centreOfMass", "runup",
                                       "surfaceElevation"};
  for (const std::string& name : functions->keys()) {
    const Dictionary& dict = functions->subDict(name);
    const std::string type = dict.get<std::string>("type");
    if (type == "frontPosition") {
      result.push_back(std::make_unique<FrontPosition>(name, dict, context));
    } else if (type == "centreOfMass") {
      result.push_back(std::make_unique<CentreOfMass>(name, dict, context));
    } else if (type == "runup") {
      result.push_back(std::make_unique<Runup>(name, dict, context));
    } else if (type == "surfaceElevation") {
      result.push_back(std::make_unique<SurfaceElevation>(name, dict, context));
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

}  // namespace pfem
