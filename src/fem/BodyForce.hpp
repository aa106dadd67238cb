#pragma once
// The body force per unit mass b(t) of the momentum equation, the same at every point.
// Today b = g (constant/g). Ground motion (an earthquake shaking the reservoir) enters
// here as b(t) = g - a_ground(t), in the frame that moves with the ground, so that it
// changes this class, not the time loop or the element.
#include "core/Vector.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

class BodyForce {
 public:
  explicit BodyForce(const Vector& gravity) : gravity_(gravity) {}
  // From constant/g (see io/Gravity.hpp).
  static BodyForce read(const Dictionary& g);

  // b at time t [m/s^2].
  Vector at(double /*time*/) const { return gravity_; }
  const Vector& gravity() const { return gravity_; }

 private:
  Vector gravity_;
};

}  // namespace pfem
