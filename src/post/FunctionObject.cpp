#include "post/FunctionObject.hpp"

#include "io/NameTable.hpp"
#include "post/CentreOfMass.hpp"
#include "post/FrontPosition.hpp"
#include "post/Runup.hpp"
#include "post/SurfaceElevation.hpp"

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
  static const NameTable<Factory> table(
      "type", {{"frontPosition", &make<FrontPosition>},
               {"centreOfMass", &make<CentreOfMass>},
               {"runup", &make<Runup>},
               {"surfaceElevation", &make<SurfaceElevation>}});
  return table;
}

}  // namespace

std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(const Dictionary* functions,
                                                                 const FunctionContext& context) {
  std::vector<std::unique_ptr<FunctionObject>> result;
  if (!functions) return result;
  for (const std::string& name : functions->keys()) {
    const Dictionary& dict = functions->subDict(name);
    result.push_back(functionTypes().select(dict, "type")(name, dict, context));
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
