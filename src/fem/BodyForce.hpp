#pragma once
// The body force per unit mass b(t) of the momentum equation, the same at every point
// (doc/theory.md, "Body force"): b = g (constant/g), and with the optional
// constant/groundMotion b(t) = g - a(t), in the frame that moves with the ground, so that
// the walls stay fixed. Without ground motion nothing is evaluated: b is g, bit for bit.
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "core/Vector.hpp"
#include "fem/GroundMotion.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

class BodyForce {
 public:
  explicit BodyForce(const Vector& gravity, std::optional<GroundMotion> ground = std::nullopt)
      : gravity_(gravity), ground_(std::move(ground)) {}
  // From constant/g (see io/Gravity.hpp) alone.
  static BodyForce read(const Dictionary& g);
  // constant/g and, when the case has one, constant/groundMotion: InputError at the file,
  // line and key of any problem in either.
  static BodyForce read(const std::filesystem::path& caseDir);

  // b at time t [m/s^2].
  Vector at(double time) const { return ground_ ? Vector(gravity_ - ground_->at(time)) : gravity_; }
  // The body force of a backward-Euler step over [t0, t1]: the mean of b over it, so that
  // the velocity the ground imparts over any steps is the record's exactly and no pulse
  // falls between step ends. g itself without ground motion.
  Vector overStep(double t0, double t1) const {
    return ground_ ? Vector(gravity_ - ground_->meanOver(t0, t1)) : gravity_;
  }
  // The longest step from t that resolves the ground motion (GroundMotion::maxStep);
  // infinity without it.
  double maxStep(double time) const {
    return ground_ ? ground_->maxStep(time) : std::numeric_limits<double>::infinity();
  }
  // g: what "up" is for the mesher (io/Gravity.hpp, upwards), which the shaking does not
  // change.
  const Vector& gravity() const { return gravity_; }
  const std::optional<GroundMotion>& groundMotion() const { return ground_; }
  // An upper bound of |b| at any time: |g| + max |a|.
  double maxMagnitude() const {
    return gravity_.stableNorm() + (ground_ ? ground_->maxMagnitude() : 0);
  }

 private:
  Vector gravity_;
  std::optional<GroundMotion> ground_;
};

}  // namespace pfem
