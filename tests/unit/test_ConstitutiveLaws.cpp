// The constitutive laws: each reads its own keys, is picked by transportModel, and gives
// the viscosity of its equation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "core/InputError.hpp"
#include "materials/BinghamMohrCoulomb.hpp"
#include "materials/Newtonian.hpp"

using namespace pfem;

namespace {
// Simple shear u = (gdot y, 0): D = [[0, gdot/2], [gdot/2, 0]].
Tensor simpleShear(double rate) {
  Tensor D;
  D << 0.0, 0.5 * rate, 0.5 * rate, 0.0;
  return D;
}

std::unique_ptr<ConstitutiveLaw> lawOf(const std::string& text) {
  return ConstitutiveLaw::New("phase", Dictionary::fromString(text, "transportProperties"));
}
}  // namespace

TEST(ConstitutiveLaw, ShearRateOfSimpleShearIsItsRate) {
  EXPECT_NEAR(shearRate(simpleShear(3.0)), 3.0, 1e-15);
  EXPECT_EQ(shearRate(Tensor::Zero()), 0.0);
}

TEST(ConstitutiveLaw, SelectedByTransportModel) {
  const auto water = lawOf("transportModel Newtonian; rho 1000; mu 1e-3;");
  EXPECT_EQ(water->model(), "Newtonian");
  EXPECT_FALSE(water->isNonlinear());
  EXPECT_EQ(water->viscosity(simpleShear(5.0), 1e4, 1e-3, {}, {}), 1e-3);
  const auto slide =
      lawOf("transportModel BinghamMohrCoulomb; rho 1379; mu 1; phi 35; c 0; n 100;");
  EXPECT_EQ(slide->model(), "BinghamMohrCoulomb");
  EXPECT_TRUE(slide->isNonlinear());
  EXPECT_EQ(ConstitutiveLaw::models(),
            (std::vector<std::string>{"Newtonian", "BinghamMohrCoulomb"}));
  try {
    lawOf("transportModel Bingham; rho 1; mu 1;");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "transportModel");
    EXPECT_NE(std::string(e.what()).find("valid words are: Newtonian, BinghamMohrCoulomb"),
              std::string::npos)
        << e.what();
  }
}

TEST(BinghamMohrCoulomb, SimpleShearGivesTheOneDimensionalLaw) {
  BinghamMohrCoulomb::Parameters m;
  m.density = 1379;
  m.viscosity = 1.0;
  m.frictionAngleDegrees = 35;
  m.cohesion = 10;
  m.regularization = 100;
  const BinghamMohrCoulomb law("landslide", m);
  const double p = 500.0;
  const double yield = 10 + p * std::tan(35 * std::numbers::pi / 180);
  EXPECT_NEAR(law.yieldStress(p), yield, 1e-12 * yield);
  EXPECT_EQ(law.yieldStress(-50.0), 10.0);  // tension carries no friction
  // tau_xy = 2 eta D_xy = eta gdot = mu gdot + tau_y (1 - exp(-n gdot)).
  for (double rate : {1e-4, 0.01, 1.0, 30.0}) {
    const double tau = law.viscosity(simpleShear(rate), p, 1e-3, {}, {}) * rate;
    const double expected = m.viscosity * rate + yield * (1 - std::exp(-m.regularization * rate));
    EXPECT_NEAR(tau, expected, 1e-12 * expected) << "rate " << rate;
  }
  // At rest the viscosity is finite: mu + n tau_y.
  EXPECT_NEAR(law.viscosity(Tensor::Zero(), p, 1e-3, {}, {}), 1.0 + 100 * yield,
              1e-12 * 100 * yield);
}

TEST(BinghamMohrCoulomb, AnElasticPhaseCarriesThreeValuesOfHistory) {
  const auto law =
      lawOf("transportModel BinghamMohrCoulomb; rho 1379; mu 1; phi 35; c 0; n 100; G 1e6;");
  ASSERT_EQ(law->historySize(), 3);
  EXPECT_EQ(law->shearModulus(), 1e6);
  const std::array<double, 3> start{1.0, -2.0, 3.0};
  std::array<double, 3> updated{};
  law->viscosity(simpleShear(1.0), 10.0, 1e-3, start, updated);
  EXPECT_EQ(updated, start);  // the elastic update is not written yet: it passes through
}
