#pragma once
// The physical scales of a case in floating point, checked before the first step (issue
// 12, row 7): gravity of 1e308 m/s^2 or a density of 1e308 kg/m^3 are numbers a double can
// hold, but the products the solver forms from them (the pressure scale rho |b| L, an
// element's mass over a step rho h^2 / dt, the stabilization's 2 rho / dt + 8 eta / h^2, the
// squares in the norms of the nonlinear loop) overflow, and the run failed with an internal
// message. Each scale must be zero or lie within [smallest, largest], so that the products
// and squares of any two stay finite; and a particle must not fall its own spacing under the
// body force faster than the shortest step allowed. The error names the file and the key to
// change.
#include <filesystem>

#include "core/CaseState.hpp"
#include "fem/BodyForce.hpp"
#include "io/Time.hpp"
#include "materials/TransportProperties.hpp"
#include "solve/PfemSolutionControls.hpp"

namespace pfem {

struct PhysicalScaleLimits {
  static constexpr double largest = 1e150;
  static constexpr double smallest = 1e-150;
};

// InputError when a scale is out of range: state (the particles' spacing and the extent
// of the nodes), the phases, the body force (its largest magnitude over the record) and the
// shortest and longest step the controls allow.
void checkPhysicalScales(const std::filesystem::path& caseDir, const CaseState& state,
                         const TransportProperties& transport, const BodyForce& bodyForce,
                         const ControlDict& control, const TimeStepControls& limits);

}  // namespace pfem
