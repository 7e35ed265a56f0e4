// The generalized-alpha method against closed forms: second order for every rho_infinity, the
// spectral radius rho_infinity at infinite frequency, the factory's key and the first window.

#include "StructureTestSupport.hpp"

#include "common/Config.hpp"
#include "structure/HingedValveModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace fsi::structure::test {
namespace {

class GeneralizedAlpha : public ::testing::TestWithParam<double> {};

// Errors at t = T for h, h/2, h/4, h/8 on a forced damped spring give an order of 2.
TEST_P(GeneralizedAlpha, SecondOrderConvergence) {
  NewmarkIntegrator method = NewmarkIntegrator::generalizedAlpha(GetParam());
  expectSecondOrderOnForcedSpring(method);
}

// A spring far too stiff for the step (ωh = 1e4): the free oscillation decays by ρ∞ per step
// (ρ∞ = 0: below 1 %; measured over steps 40 to 80; the double root at −ρ∞ adds a factor (80/40)^(1/40) = 1.018).
TEST_P(GeneralizedAlpha, SpectralRadiusAtInfiniteFrequency) {
  const double rho = GetParam();
  const double I = sjmInertia, k = 1e-4, w = std::sqrt(k / I), h = 1e4 / w;
  NewmarkIntegrator method = NewmarkIntegrator::generalizedAlpha(rho);
  std::vector<double> amplitude;
  integrate(method, freeBody(I, k), 0.1, 0.0, 0.0, 0.0, 80 * h, 80, [&](int, const BodyState& s, double) {
    amplitude.push_back(std::hypot(s.theta, s.omega / w));
  });
  const double perStep = std::pow(amplitude[79] / amplitude[39], 1.0 / 40.0);
  report("decay_per_step", perStep);
  if (rho == 0.0) {
    EXPECT_LT(perStep, 0.01); // O(1/(ωh)) at a finite ωh
  } else {
    EXPECT_NEAR(perStep / rho, 1.0, 0.03);
  }
}

INSTANTIATE_TEST_SUITE_P(RhoInfinity, GeneralizedAlpha, ::testing::Values(0.0, 0.5, 0.9),
                         [](const auto& info) { return "rho" + std::to_string(int(10 * info.param)); });

// ρ∞ = 1 is the average acceleration method: the free spring's angles are Newmark's (β = 1/4,
// γ = 1/2) to round-off, the energy kept.
TEST(GeneralizedAlphaMethod, RhoOneIsAverageAcceleration) {
  const double I = sjmInertia, k = 1e-4, period = 2.0 * std::numbers::pi * std::sqrt(I / k);
  NewmarkIntegrator alpha = NewmarkIntegrator::generalizedAlpha(1.0);
  NewmarkIntegrator newmark(0.25, 0.5);
  EXPECT_DOUBLE_EQ(alpha.beta(), 0.25);
  EXPECT_DOUBLE_EQ(alpha.gamma(), 0.5);
  EXPECT_DOUBLE_EQ(alpha.alphaM(), 0.5);
  EXPECT_DOUBLE_EQ(alpha.alphaF(), 0.5);
  std::vector<double> a, b;
  integrate(alpha, freeBody(I, k), 0.1, 0.0, 0.0, 0.0, 5 * period, 100,
            [&](int, const BodyState& s, double) { a.push_back(s.theta); });
  integrate(newmark, freeBody(I, k), 0.1, 0.0, 0.0, 0.0, 5 * period, 100,
            [&](int, const BodyState& s, double) { b.push_back(s.theta); });
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(alpha.name(), "generalized_alpha(rho_infinity=1)");
  EXPECT_THROW(NewmarkIntegrator::generalizedAlpha(-0.1), fsi::Error);
  EXPECT_THROW(NewmarkIntegrator::generalizedAlpha(1.5), fsi::Error);
}

// The factory's key, and a first window that starts from the equation of motion's acceleration:
// a constant moment gives the parabola exactly (as Newmark does).
TEST(GeneralizedAlphaMethod, ModelFromConfigStartsFromTheEquationOfMotion) {
  const auto config = common::Config::fromString(
      "[structure]\nmodel = \"hinged_plate\"\ninertia = 1e-8\nclosed_deg = 0\nopen_deg = 90\ninitial_deg = 10\n"
      "integrator = \"generalized_alpha\"\nrho_infinity = 0.2\n",
      "case.toml");
  auto model = makeStructureModel(config);
  const auto* valve = dynamic_cast<const HingedValveModel*>(model.get());
  ASSERT_NE(valve, nullptr);
  EXPECT_EQ(valve->integrator().name(), "generalized_alpha(rho_infinity=0.2)");
  const double M = 1e-6, I = 1e-8, h = 1e-4, theta0 = 10.0 * degree;
  double t = 0.0;
  for (int n = 0; n < 20; ++n) {
    model->saveState();
    model->advance(t, h, {M});
    model->accept();
    t += h;
  }
  const BodyState s = model->state()[0];
  EXPECT_NEAR(s.theta, theta0 + 0.5 * M / I * t * t, 1e-12);
  EXPECT_NEAR(s.omega, M / I * t, 1e-9);
  EXPECT_NEAR(s.alpha, M / I, 1e-6);
  const auto bad = common::Config::fromString(
      "[structure]\nmodel = \"hinged_plate\"\ninertia = 1e-8\nclosed_deg = 0\nopen_deg = 90\n"
      "integrator = \"generalized_alpha\"\nrho_infinity = 2\n",
      "case.toml");
  try {
    makeStructureModel(bad);
    ADD_FAILURE() << "rho_infinity = 2 was taken";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("rho_infinity"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace fsi::structure::test
