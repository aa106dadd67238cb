#include "post/VolumeAudit.hpp"

#include <algorithm>
#include <cmath>

namespace pfem {

namespace {
std::vector<std::string> columnsFor(const std::vector<std::string>& names) {
  std::vector<std::string> columns{"time"};
  for (const auto& n : names) columns.push_back("V_" + n);
  for (const auto& n : names) columns.push_back("drift_" + n);
  for (const auto& n : names) columns.push_back("removed_" + n);
  return columns;
}
}  // namespace

VolumeAudit::VolumeAudit(const std::filesystem::path& file, std::vector<std::string> materialNames,
                         std::vector<double> initial)
    : file_(file, columnsFor(materialNames),
            {"Volume (area per unit depth, m^2) of each material and its drift (V - V0)/V0"}),
      names_(std::move(materialNames)),
      initial_(std::move(initial)),
      maxPerMaterial_(names_.size(), 0.0),
      finalPerMaterial_(names_.size(), 0.0),
      removed_(names_.size(), 0.0) {}

namespace {
std::string initialVolumeKey(const std::string& material) { return "initialVolume." + material; }
std::string removedVolumeKey(const std::string& material) { return "removedVolume." + material; }
}  // namespace

void VolumeAudit::restore(const CaseState& state) {
  for (std::size_t m = 0; m < names_.size(); ++m) {
    const auto saved = state.solverState.find(initialVolumeKey(names_[m]));
    if (saved != state.solverState.end()) initial_[m] = saved->second;
    const auto removed = state.solverState.find(removedVolumeKey(names_[m]));
    if (removed != state.solverState.end()) removed_[m] = removed->second;
  }
}

void VolumeAudit::save(CaseState& state) const {
  for (std::size_t m = 0; m < names_.size(); ++m) {
    state.solverState[initialVolumeKey(names_[m])] = initial_[m];
    // Only when some left: the folders of runs that lose nothing stay as they were.
    if (removed_[m] > 0) state.solverState[removedVolumeKey(names_[m])] = removed_[m];
  }
}

void VolumeAudit::removed(const std::vector<double>& volume) {
  for (std::size_t m = 0; m < volume.size() && m < removed_.size(); ++m) removed_[m] += volume[m];
}

std::vector<double> VolumeAudit::reference() const {
  std::vector<double> result(initial_.size());
  for (std::size_t m = 0; m < initial_.size(); ++m)
    result[m] = std::max(0.0, initial_[m] - removed_[m]);
  return result;
}

void VolumeAudit::record(double time, const std::vector<double>& areas) {
  std::vector<double> row{time};
  row.insert(row.end(), areas.begin(), areas.end());
  current_ = 0.0;
  for (std::size_t m = 0; m < names_.size(); ++m) {
    const double drift = initial_[m] > 0 ? (areas[m] - initial_[m]) / initial_[m] : 0.0;
    row.push_back(drift);
    finalPerMaterial_[m] = drift;
    maxPerMaterial_[m] = std::max(maxPerMaterial_[m], std::abs(drift));
    if (std::abs(drift) > std::abs(current_)) current_ = drift;
  }
  max_ = std::max(max_, std::abs(current_));
  row.insert(row.end(), removed_.begin(), removed_.end());
  file_.append(row);
}

}  // namespace pfem
