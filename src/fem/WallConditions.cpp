#include "fem/WallConditions.hpp"

#include "io/NameTable.hpp"

namespace pfem::fem {

namespace {

using Reader = std::shared_ptr<const WallCondition> (*)(const Dictionary&);

const NameTable<Reader>& wallTypes() {
  static const NameTable<Reader> table(
      "type",
      {{NoSlip::typeName, [](const Dictionary& dict) -> std::shared_ptr<const WallCondition> {
          dict.checkKeys({"type"});
          return std::make_shared<NoSlip>();
        }}});
  return table;
}

const std::shared_ptr<const WallCondition>& noSlip() {
  static const std::shared_ptr<const WallCondition> condition = std::make_shared<NoSlip>();
  return condition;
}

}  // namespace

WallConditions::WallConditions(const std::vector<std::string>& patchNames)
    : conditions_(patchNames.size(), noSlip()) {}

WallConditions WallConditions::read(const Dictionary* dict,
                                    const std::vector<std::string>& patchNames) {
  WallConditions conditions(patchNames);
  if (!dict) return conditions;
  std::vector<std::string> allowed{"FoamFile"};
  allowed.insert(allowed.end(), patchNames.begin(), patchNames.end());
  dict->checkKeys(allowed);
  for (std::size_t patch = 0; patch < patchNames.size(); ++patch)
    if (const Dictionary* entry = dict->findDict(patchNames[patch]))
      conditions.conditions_[patch] = wallTypes().select(*entry, "type")(*entry);
  return conditions;
}

const WallCondition& WallConditions::operator[](int patch) const {
  return patch >= 0 && patch < static_cast<int>(conditions_.size()) ? *conditions_[patch]
                                                                    : *noSlip();
}

std::vector<NodeConstraint> WallConditions::constraints(const Nodes& nodes,
                                                        const std::vector<Vector>& normals) const {
  std::vector<NodeConstraint> result(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes.isWall(n))
      result[n] =
          (*this)[nodes.patch[n]].constraint(normals.empty() ? Vector::Zero().eval() : normals[n]);
    else if (nodes.flags[n] & NodeFlag::freeSurface)
      result[n].fixed = NodeConstraint::pressure;  // traction-free surface
  }
  return result;
}

}  // namespace pfem::fem
