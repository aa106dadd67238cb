// The constitutive laws: each reads its own keys, is picked by transportModel, and gives
// the viscosity of its equation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <optional>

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

// rho, mu, phi [degrees], c, n and, when given, G.
BinghamMohrCoulomb landslideLaw(double rho, double mu, double phi, double c, double n,
                                std::optional<double> G = std::nullopt) {
  BinghamMohrCoulomb::Parameters m;
  m.density = rho;
  m.viscosity = mu;
  m.frictionAngleDegrees = phi;
  m.cohesion = c;
  m.regularization = n;
  m.shearModulus = G;
  return BinghamMohrCoulomb("landslide", m);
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
  EXPECT_EQ(water->viscosity(simpleShear(5.0), 1e4), 1e-3);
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
  const BinghamMohrCoulomb law = landslideLaw(1379, 1.0, 35, 10, 100);
  const double p = 500.0;
  const double yield = 10 + p * std::tan(35 * std::numbers::pi / 180);
  EXPECT_NEAR(law.yieldStress(p), yield, 1e-12 * yield);
  EXPECT_EQ(law.yieldStress(-50.0), 10.0);  // tension carries no friction
  // tau_xy = 2 eta D_xy = eta gdot = mu gdot + tau_y (1 - exp(-n gdot)).
  for (double rate : {1e-4, 0.01, 1.0, 30.0}) {
    const double tau = law.viscosity(simpleShear(rate), p) * rate;
    const double expected = 1.0 * rate + yield * (1 - std::exp(-100 * rate));
    EXPECT_NEAR(tau, expected, 1e-12 * expected) << "rate " << rate;
  }
  // At rest the viscosity is finite: mu + n tau_y.
  EXPECT_NEAR(law.viscosity(Tensor::Zero(), p), 1.0 + 100 * yield, 1e-12 * 100 * yield);
}

// The regularized term tau_y (1 - exp(-n g)) / g over 18 decades of the shear rate, against
// its closed form in long double (and, where n g is small, its series n (1 - n g / 2 + ...)),
// so that neither the cancellation of 1 - exp(-n g) nor the division by a tiny g costs digits.
TEST(BinghamMohrCoulomb, ViscosityAndItsLimitAtRestWithoutCancellation) {
  const BinghamMohrCoulomb law = landslideLaw(2000, 0.5, 30, 200, 1000);
  const double p = 1e4;
  const long double yield = 200.0L + 1e4L * std::tan(30.0L * std::numbers::pi_v<long double> / 180);
  for (double rate = 1e-12; rate <= 1e6 * 1.0001; rate *= 10) {
    const long double ng = 1000.0L * rate;
    const long double regularized = ng < 1e-4L
                                        ? 1000.0L * (1 - ng / 2 + ng * ng / 6 - ng * ng * ng / 24)
                                        : -std::expm1(-ng) / static_cast<long double>(rate);
    const double expected = static_cast<double>(0.5L + yield * regularized);
    EXPECT_NEAR(law.viscosity(simpleShear(rate), p), expected, 4e-16 * expected) << "rate " << rate;
  }
  EXPECT_NEAR(law.viscosity(Tensor::Zero(), p), static_cast<double>(0.5L + 1000 * yield),
              4e-16 * 1000 * static_cast<double>(yield));
}

namespace {
BinghamMohrCoulomb elasticLaw(double cohesion) {
  return landslideLaw(2000, 1.0, 0, cohesion, 100, 1e6);
}
Tensor stressOf(const std::array<double, 3>& h) {
  Tensor t;
  t << h[0], h[2], h[2], h[1];
  return t;
}
}  // namespace

TEST(BinghamMohrCoulomb, AnElasticPhaseCarriesThreeValuesOfHistory) {
  const auto law =
      lawOf("transportModel BinghamMohrCoulomb; rho 1379; mu 1; phi 35; c 0; n 100; G 1e6;");
  ASSERT_EQ(law->historySize(), 3);
  EXPECT_EQ(law->shearModulus(), 1e6);
  EXPECT_EQ(
      lawOf("transportModel BinghamMohrCoulomb; rho 1; mu 1; phi 35; c 0; n 100;")->historySize(),
      0);
}

// Below yield (paper eq. 6): tau = 2 mu D + tau_e with tau_e^{n+1} = tau_e^n + 2 G dt D, i.e.
// the step sees the viscosity mu + G dt and the prestress tau_e^n; in simple shear, n steps
// of rate gdot load tau_xy = G gdot n dt (the elastic strain times G).
TEST(BinghamMohrCoulomb, ElasticLoadingBelowYieldAccumulatesTheStrain) {
  const BinghamMohrCoulomb law = elasticLaw(1e4);
  const double rate = 1e-2, dt = 1e-3;
  std::array<double, 3> history{0, 0, 0}, updated{};
  for (int step = 1; step <= 100; ++step) {
    const StressResponse r = law.evaluate(simpleShear(rate), 0.0, 0.0, dt, history, updated);
    EXPECT_DOUBLE_EQ(r.viscosity, 1.0 + 1e6 * dt);
    EXPECT_DOUBLE_EQ(r.prestress(0, 1), history[2]);
    history = updated;
    EXPECT_NEAR(history[2], 1e6 * rate * step * dt, 1e-9) << "step " << step;
  }
  EXPECT_EQ(history[0], 0.0);
  EXPECT_EQ(history[1], 0.0);
  // Post-processing (dt = 0): the stress of the state, 2 mu D + tau_e.
  const StressResponse now = law.evaluate(simpleShear(rate), 0.0, 0.0, 0.0, history, updated);
  EXPECT_EQ(now.viscosity, 1.0);
  EXPECT_EQ(now.prestress, stressOf(history));
  EXPECT_EQ(updated, history);
}

// The objective update: a body that only turns (D = 0, spin w) keeps its stress's invariants
// and turns it by w dt: a uniaxial stress diag(s, -s) turned by 45 degrees is pure shear.
TEST(BinghamMohrCoulomb, ElasticStressTurnsWithTheMaterial) {
  const BinghamMohrCoulomb law = elasticLaw(1e4);
  const std::array<double, 3> start{1000.0, -1000.0, 0.0};
  std::array<double, 3> updated{};
  const double dt = 1e-2, spin = (std::numbers::pi / 4) / dt;
  law.evaluate(Tensor::Zero(), spin, 0.0, dt, start, updated);
  EXPECT_NEAR(updated[0], 0.0, 1e-9);
  EXPECT_NEAR(updated[1], 0.0, 1e-9);
  EXPECT_NEAR(updated[2], 1000.0, 1e-9);  // rotated counter-clockwise: +s on xy
  EXPECT_NEAR(stressOf(updated).squaredNorm(), stressOf(start).squaredNorm(), 1e-6);
}

// At the yield stress the elastic strain is released and the material flows as the Bingham
// fluid (paper eq. 6: gamma_e = 0 for tau >= tau_y).
TEST(BinghamMohrCoulomb, YieldReleasesTheElasticStress) {
  const BinghamMohrCoulomb law = elasticLaw(100.0);  // tau_y = c = 100 Pa
  const double rate = 1.0, dt = 1e-6;                // each step adds G dt gdot = 1 Pa to tau_xy
  // Below: 2 mu D + tau_e = 1 + (97.5 + 1) < 100 in tau_xy.
  std::array<double, 3> history{0, 0, 97.5}, updated{};
  StressResponse r = law.evaluate(simpleShear(rate), 0.0, 0.0, dt, history, updated);
  EXPECT_DOUBLE_EQ(r.viscosity, 1.0 + 1e6 * dt);
  EXPECT_NEAR(updated[2], 98.5, 1e-12);
  // One step more reaches yield (1 + 98.5 + 1 > 100): released, viscoplastic.
  history = updated;
  r = law.evaluate(simpleShear(rate), 0.0, 0.0, dt, history, updated);
  EXPECT_EQ(updated, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(r.prestress, Tensor::Zero());
  EXPECT_NEAR(r.viscosity * rate, 1.0 * rate + 100.0 * (1 - std::exp(-100.0 * rate)), 1e-12);
}

// The slope d eta / d|gdot| that the step solver's tangent uses, against central
// differences of the viscosity, from the series near rest to the flowing range.
TEST(BinghamMohrCoulomb, ViscositySlopeIsTheDerivativeOfTheViscosity) {
  const BinghamMohrCoulomb law = landslideLaw(2000, 0.5, 30, 200, 1000);
  for (double rate : {1e-9, 1e-7, 1e-5, 1e-3, 0.1, 10.0}) {
    const double d = 1e-4 * rate;
    const double slope = law.evaluate(simpleShear(rate), 0, 1e4, 0, {}, {}).viscositySlope;
    const double difference =
        (law.viscosity(simpleShear(rate + d), 1e4) - law.viscosity(simpleShear(rate - d), 1e4)) /
        (2 * d);
    EXPECT_NEAR(slope, difference, 1e-6 * std::abs(slope) + 1e-9) << "rate " << rate;
  }
}
