#include "fem/BodyForce.hpp"

#include "io/Gravity.hpp"

namespace pfem {

BodyForce BodyForce::read(const Dictionary& g) { return BodyForce(readGravity(g)); }

}  // namespace pfem
