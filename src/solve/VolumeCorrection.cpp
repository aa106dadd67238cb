#include "solve/VolumeCorrection.hpp"

#include <stdexcept>

namespace pfem {

VolumeCorrection::VolumeCorrection(const VolumeCorrectionControls& controls,
                                   std::vector<double> initialVolumes)
    : controls_(controls),
      initial_(std::move(initialVolumes)),
      reference_(initial_),
      current_(initial_.size(), 0.0),
      rates_(initial_.size(), 0.0),
      requested_(initial_.size(), 0.0) {}

const std::vector<double>& VolumeCorrection::dilationRates(const std::vector<double>& current,
                                                           double courantStep) {
  if (current.size() != initial_.size())
    throw std::logic_error("VolumeCorrection: one current volume per material expected");
  if (!(courantStep > 0)) throw std::logic_error("VolumeCorrection: the step must be positive");
  const double relaxationTime = controls_.relaxationSteps * courantStep;
  current_ = current;
  for (std::size_t m = 0; m < initial_.size(); ++m)
    rates_[m] = controls_.active && current[m] > 0
                    ? (reference_[m] - current[m]) / (current[m] * relaxationTime)
                    : 0.0;
  return rates_;
}

void VolumeCorrection::stepAccepted(double dt) {
  for (std::size_t m = 0; m < initial_.size(); ++m)
    if (initial_[m] > 0) requested_[m] += rates_[m] * current_[m] * dt / initial_[m];
}

void VolumeCorrection::setReference(const std::vector<double>& reference) {
  if (reference.size() != initial_.size())
    throw std::logic_error("VolumeCorrection: one reference volume per material expected");
  reference_ = reference;
}

}  // namespace pfem
