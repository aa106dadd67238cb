#pragma once
// The volume (area, in 2D) of each material as the mesh sees it (doc/theory.md, "Volume
// audit and correction"). PFEM gains or loses volume through the alpha shape and the free-surface
// pressure condition; the drift |V - V0| / V0 is a first-class output.
#include <filesystem>
#include <vector>

#include "core/CaseState.hpp"
#include "mesh/MaterialAreas.hpp"
#include "post/DataFile.hpp"

namespace pfem {

class VolumeAudit {
 public:
  // Writes `file` (postProcessing/volume/<startTime>/volume.dat). initial: V0 per material
  // (the volumes at the start; restore() replaces them by those of the case's first time).
  VolumeAudit(const std::filesystem::path& file, std::vector<std::string> materialNames,
              std::vector<double> initial);

  // Restart state: V0 of each material, so that a restarted run measures the drift from
  // the case's first time, not from where it restarted. restore() keeps the initial
  // volumes given to the constructor for a material the folder has none for.
  void restore(const CaseState& state);
  void save(CaseState& state) const;

  void record(double time, const std::vector<double>& areas);
  void flush() const { file_.flush(); }

  // (V - V0) / V0 of the material that drifted most, with its sign, now; and the
  // largest |V - V0| / V0 over materials and the run.
  double currentDrift() const { return current_; }
  double maxDrift() const { return max_; }
  double maxDrift(std::size_t material) const { return maxPerMaterial_[material]; }
  double finalDrift(std::size_t material) const { return finalPerMaterial_[material]; }
  const std::vector<double>& initial() const { return initial_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  DataFile file_;
  std::vector<std::string> names_;
  std::vector<double> initial_, maxPerMaterial_, finalPerMaterial_;
  double current_ = 0.0, max_ = 0.0;
};

}  // namespace pfem
