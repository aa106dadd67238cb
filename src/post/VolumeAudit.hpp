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

  // Restart state: V0 of each material and the volume that left, so that a restarted run measures
  // the drift from the case's first time, not from where it restarted. restore() keeps the initial
  // volumes given to the constructor for a material the folder has none for.
  void restore(const CaseState& state);
  void save(CaseState& state) const;

  void record(double time, const std::vector<double>& areas);
  // The volume of particles that left the domain (per material; empty for none): it leaves
  // the reference the volume correction aims at, and is written as a column of its own and
  // in the summary, so that water that left is neither replaced nor hidden in the drift.
  void removed(const std::vector<double>& volume);
  // V0 less what left the domain, per material: the volume correction's target.
  std::vector<double> reference() const;
  double removedFraction(std::size_t material) const {
    return initial_[material] > 0 ? removed_[material] / initial_[material] : 0.0;
  }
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
  std::vector<double> initial_, maxPerMaterial_, finalPerMaterial_, removed_;
  double current_ = 0.0, max_ = 0.0;
};

}  // namespace pfem
