#pragma once
// What an element whose particles carry different materials takes (doc/theory.md, "Two
// materials in one mesh"). Water and landslide particles are triangulated together, so the
// triangles along their interface have particles of both; wall nodes carry no material.
//
// Density: the mean of its particles' densities. The lumped mass gives each node a third
// of rho_e A_e, so the mesh's total mass is the sum of each particle's density times its
// share of area, whichever particles meet in an element.
//
// Stress: each particle's law is evaluated at the element's strain rate and pressure (with
// that particle's history), and the element takes the stress of the law held by the
// majority of its particles (the mean of their responses), or the mean of all responses
// when no law holds a majority (a wall node and one particle of each). A mean over every
// particle would smear a landslide's viscosity, up to 1e10 times water's, into the water
// elements that touch it and glue the water to it; the majority keeps the interface one
// element sharp, at the line where each side's particles are the majority.
#include <span>

#include "materials/ConstitutiveLaw.hpp"

namespace pfem {

// laws[k]: the law index of particle k of the element; densities[k]: its law's density.
double elementDensity(std::span<const int> laws, std::span<const double> densities);

// laws[k]: the law index of particle k of the element; responses[k]: its law's response.
StressResponse elementStress(std::span<const int> laws, std::span<const StressResponse> responses);

}  // namespace pfem
