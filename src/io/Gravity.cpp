#include "io/Gravity.hpp"

namespace pfem {

Vector readGravity(const Dictionary& dict) {
  dict.checkKeys({"FoamFile", "dimensions", "value"});
  if (const Entry* d = dict.findEntry("dimensions")) {
    const auto& items = d->items();
    if (items.size() != 1 || items[0].kind != ValueItem::Kind::dimensions)
      d->error("expected a dimension set such as [0 1 -2 0 0 0 0]");
    Dimensions found;
    for (std::size_t k = 0; k < 7 && k < items[0].items.size(); ++k)
      found.exponents[k] = int(items[0].items[k].number);
    if (!(found == dimensions::acceleration))
      d->error("expected the dimensions of an acceleration " + dimensions::acceleration.str() +
               ", found " + found.str());
  }
  return dict.get<Vector>("value");
}

}  // namespace pfem
