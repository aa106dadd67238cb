#include "fem/BodyForce.hpp"

#include "io/Gravity.hpp"

namespace pfem {

BodyForce BodyForce::read(const Dictionary& g) { return BodyForce(readGravity(g)); }

BodyForce BodyForce::read(const std::filesystem::path& caseDir) {
  const Vector gravity = readGravity(Dictionary::fromFile(caseDir / "constant" / "g"));
  const std::filesystem::path file = caseDir / "constant" / "groundMotion";
  if (!std::filesystem::exists(file)) return BodyForce(gravity);
  return BodyForce(gravity, GroundMotion::read(Dictionary::fromFile(file)));
}

}  // namespace pfem
