#include "core/Nodes.hpp"

#include <stdexcept>

namespace pfem {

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
  if (!elasticStress.empty()) elasticStress.push_back({0.0, 0.0, 0.0});
  return x.size() - 1;
}

void Nodes::reserve(std::size_t n) {
  x.reserve(n);
  u.reserve(n);
  p.reserve(n);
  h.reserve(n);
  id.reserve(n);
  material.reserve(n);
  patch.reserve(n);
  flags.reserve(n);
  if (!elasticStress.empty()) elasticStress.reserve(n);
}

void Nodes::resize(std::size_t n, bool withElasticStress) {
  x.resize(n);
  u.resize(n);
  p.resize(n);
  h.resize(n);
  id.resize(n);
  material.resize(n);
  patch.resize(n);
  flags.resize(n);
  if (withElasticStress) elasticStress.resize(n);
  else elasticStress.clear();
}

namespace {
template <class T>
void compactArray(std::vector<T>& a, const std::vector<bool>& keep) {
  if (a.empty()) return;
  std::size_t j = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[j++] = a[i];
  a.resize(j);
}
}  // namespace

void Nodes::compact(const std::vector<bool>& keep) {
  if (keep.size() != size()) throw std::logic_error("Nodes::compact: mask has the wrong size");
  compactArray(x, keep);
  compactArray(u, keep);
  compactArray(p, keep);
  compactArray(h, keep);
  compactArray(id, keep);
  compactArray(material, keep);
  compactArray(patch, keep);
  compactArray(flags, keep);
  compactArray(elasticStress, keep);
}

void Nodes::checkConsistent() const {
  const std::size_t n = x.size();
  if (u.size() != n || p.size() != n || h.size() != n || id.size() != n ||
      material.size() != n || patch.size() != n || flags.size() != n ||
      (!elasticStress.empty() && elasticStress.size() != n))
    throw std::logic_error("Nodes: arrays of different lengths");
}

}  // namespace pfem
