// An element with particles of several materials takes the stress of the law held by the
// majority of its particles, and the mean of all when none holds one.
#include <gtest/gtest.h>

#include <array>

#include "materials/ElementMaterial.hpp"

using namespace pfem;

TEST(ElementMaterial, OneMaterialIsItsMean) {
  const std::array<int, 3> laws{0, 0, 0};
  const std::array<StressResponse, 3> r{StressResponse{1.0}, StressResponse{2.0},
                                        StressResponse{6.0}};
  EXPECT_DOUBLE_EQ(elementStress(laws, r).viscosity, 3.0);
}

TEST(ElementMaterial, TheMajorityLawTakesTheElement) {
  Tensor prestress;
  prestress << 1, 2, 2, -1;
  const std::array<int, 3> laws{1, 0, 1};
  const std::array<StressResponse, 3> r{StressResponse{1e6, prestress}, StressResponse{1e-3},
                                        StressResponse{3e6, prestress}};
  const StressResponse e = elementStress(laws, r);
  EXPECT_DOUBLE_EQ(e.viscosity, 2e6);
  EXPECT_EQ(e.prestress, prestress);
  // Water the majority: water's viscosity, no prestress.
  const std::array<int, 3> water{0, 1, 0};
  const std::array<StressResponse, 3> w{StressResponse{1e-3}, StressResponse{1e6, prestress},
                                        StressResponse{1e-3}};
  EXPECT_EQ(elementStress(water, w).viscosity, 1e-3);
  EXPECT_EQ(elementStress(water, w).prestress, Tensor::Zero());
}

TEST(ElementMaterial, WithoutMajorityTheMeanOfAll) {
  // A wall node and one particle of each material.
  const std::array<int, 2> laws{0, 1};
  const std::array<StressResponse, 2> r{StressResponse{1.0}, StressResponse{3.0}};
  EXPECT_DOUBLE_EQ(elementStress(laws, r).viscosity, 2.0);
  const std::array<int, 1> one{1};
  EXPECT_EQ(elementStress(one, std::span(r).subspan(1)).viscosity, 3.0);
}

// The density of an element is the mean of its materials', each counted once: both
// triangles of a lattice cell on an interface between rows (two particles of one material
// and one of the other, in turn) get the same density, which a continuous pressure can
// balance.
TEST(ElementMaterial, DensityIsTheMeanOfTheMaterialsPresent) {
  const std::array<int, 3> one{0, 0, 0};
  const std::array<double, 3> water{1000, 1000, 1000};
  EXPECT_EQ(elementDensity(one, water), 1000);
  const std::array<int, 3> twoSlide{1, 1, 0}, twoWater{0, 1, 0};
  const std::array<double, 3> a{2000, 2000, 1000}, b{1000, 2000, 1000};
  EXPECT_EQ(elementDensity(twoSlide, a), 1500);
  EXPECT_EQ(elementDensity(twoWater, b), 1500);
  const std::array<int, 2> wallAndTwo{0, 1};
  const std::array<double, 2> c{1000, 2000};
  EXPECT_EQ(elementDensity(wallAndTwo, c), 1500);
}
