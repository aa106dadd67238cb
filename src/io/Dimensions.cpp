#include "io/Dimensions.hpp"

namespace pfem {

std::string Dimensions::str() const {
  std::string text = "[";
  for (std::size_t i = 0; i < exponents.size(); ++i)
    text.append(i ? " " : "").append(std::to_string(exponents[i]));
  return text + "]";
}

}  // namespace pfem
