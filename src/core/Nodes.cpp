#include "core/Nodes.hpp"

#include <stdexcept>
#include <type_traits>

namespace pfem {

namespace {

// The mean of two values of a field (a merge, a midpoint).
template <class T>
T mean(const T& a, const T& b) {
  if constexpr (std::is_integral_v<T>) {
    throw std::logic_error("Nodes: a whole-number field cannot be averaged");
  } else if constexpr (std::is_same_v<T, std::array<double, 3>>) {
    T m;
    for (std::size_t k = 0; k < m.size(); ++k) m[k] = 0.5 * (a[k] + b[k]);
    return m;
  } else {
    return T(0.5 * (a + b));
  }
}

template <class T>
void compactArray(std::vector<T>& a, const std::vector<bool>& keep) {
  if (a.empty()) return;
  std::size_t j = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[j++] = a[i];
  a.resize(j);
}

template <class T>
void permuteArray(std::vector<T>& a, const std::vector<int>& order) {
  if (a.empty()) return;
  std::vector<T> b(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}

}  // namespace

std::size_t Nodes::add(const Vector& position, const Vector& velocity, double spacing,
                       std::int64_t nodeId, int materialIndex, int patchIndex,
                       std::uint8_t nodeFlags) {
  x.push_back(position);
  u.push_back(velocity);
  p.push_back(0.0);
  h.push_back(spacing);
  id.push_back(nodeId);
  material.push_back(materialIndex);
  patch.push_back(patchIndex);
  flags.push_back(nodeFlags);
  forEachField([this](const auto& field) {
    auto& values = this->*field.values;
    if (field.history && !values.empty()) values.push_back(field.initial);
  });
  return x.size() - 1;
}

void Nodes::merge(std::size_t from, std::size_t into) {
  forEachField([&](const auto& field) {
    auto& values = this->*field.values;
    if (field.onMerge == Blend::mean && !values.empty())
      values[into] = mean(values[from], values[into]);
  });
}

std::size_t Nodes::insertBetween(std::size_t a, std::size_t b, std::size_t owner,
                                 std::int64_t nodeId) {
  forEachField([&](const auto& field) {
    auto& values = this->*field.values;
    if (field.history && values.empty()) return;
    using T = typename std::decay_t<decltype(field)>::value_type;
    T value = field.initial;
    if (field.onInsert == Blend::mean)
      value = mean(values[a], values[b]);
    else if (field.onInsert == Blend::owner)
      value = values[owner];
    values.push_back(value);
  });
  id.back() = nodeId;
  return size() - 1;
}

void Nodes::reserve(std::size_t n) {
  forEachField([&](const auto& field) {
    auto& values = this->*field.values;
    if (!field.history || !values.empty()) values.reserve(n);
  });
}

void Nodes::resize(std::size_t n, bool withHistory) {
  forEachField([&](const auto& field) {
    auto& values = this->*field.values;
    if (!field.history || withHistory)
      values.resize(n);
    else
      values.clear();
  });
}

void Nodes::compact(const std::vector<bool>& keep) {
  if (keep.size() != size()) throw std::logic_error("Nodes::compact: mask has the wrong size");
  forEachField([&](const auto& field) { compactArray(this->*field.values, keep); });
}

void Nodes::permute(const std::vector<int>& order) {
  if (order.size() != size()) throw std::logic_error("Nodes::permute: order has the wrong size");
  forEachField([&](const auto& field) { permuteArray(this->*field.values, order); });
}

void Nodes::checkConsistent() const {
  const std::size_t n = x.size();
  bool consistent = true;
  forEachField([&](const auto& field) {
    const auto& values = this->*field.values;
    if (values.size() != n && !(field.history && values.empty())) consistent = false;
  });
  if (!consistent) throw std::logic_error("Nodes: arrays of different lengths");
}

}  // namespace pfem
