// Newmark and CVODE against closed-form solutions of a free hinged body (stops out of reach).

#include "StructureTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace fsi::structure::test {
namespace {

class FreeBody : public ::testing::TestWithParam<Kind> {};

// θ = θ0 + ω0 t + M t²/(2I): Newmark is exact (to round-off) for a constant acceleration.
TEST_P(FreeBody, ConstantMomentMatchesParabola) {
  const double I = sjmInertia, M = 1e-6, theta0 = 0.5, omega0 = 1.0, T = 0.02;
  auto integrator = makeIntegrator(GetParam());
  double worstTheta = 0.0, worstOmega = 0.0, worstAlpha = 0.0;
  integrate(*integrator, freeBody(I), theta0, omega0, M, M, T, 40, [&](int, const BodyState& s, double t) {
    worstTheta = std::max(worstTheta, std::abs(s.theta - (theta0 + omega0 * t + M * t * t / (2 * I))));
    worstOmega = std::max(worstOmega, std::abs(s.omega - (omega0 + M * t / I)));
    worstAlpha = std::max(worstAlpha, std::abs(s.alpha - M / I));
  });
  // CVODE (rtol 1e-8, restarted at each of the 40 steps): measured 1.9e-9 rad.
  const double tolTheta = GetParam() == Kind::Newmark ? 1e-14 : 2e-8;
  const double tolOmega = GetParam() == Kind::Newmark ? 1e-12 : 1e-9;
  report("max_theta_error_rad", worstTheta);
  report("max_omega_error_rad_per_s", worstOmega);
  EXPECT_LT(worstTheta, tolTheta);
  EXPECT_LT(worstOmega, tolOmega);
  EXPECT_LT(worstAlpha, 1e-9);
}

// Damped spring (damping ratio 0.1) under a linearly growing moment over three periods.
TEST_P(FreeBody, DampedSpringMatchesUnderdampedSolution) {
  const double I = sjmInertia, k = 1e-4, zeta = 0.1;
  const double c = 2.0 * zeta * std::sqrt(k * I);
  const Oscillator exact{I, k, c, 0.0, 2e-6, 1e-4, 0.1, 0.0};
  const double period = 2.0 * std::numbers::pi / exact.natural();
  const double T = 3.0 * period;
  auto integrator = makeIntegrator(GetParam());
  double worst = 0.0;
  HingeBody body = freeBody(I, k, c);
  // Newmark: phase error 2π (ωh)²/12 per period with 2000 steps per period, 1.5e-5 rad after
  // 3 periods, times the decayed amplitude 0.1 e^(-1.9): ~2.3e-7 rad. CVODE adapts its own steps
  // inside 60 steps of T/60 (measured 2e-8 rad).
  const int steps = GetParam() == Kind::Newmark ? 6000 : 60;
  integrate(*integrator, body, 0.1, 0.0, exact.a, exact.a + exact.b * T, T, steps,
            [&](int, const BodyState& s, double t) { worst = std::max(worst, std::abs(s.theta - exact.theta(t))); });
  const double tol = GetParam() == Kind::Newmark ? 1e-6 : 1e-7;
  report("max_theta_error_rad", worst);
  EXPECT_LT(worst, tol);
  EXPECT_GT(worst, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Integrators, FreeBody, ::testing::Values(Kind::Newmark, Kind::Cvode),
                         [](const auto& info) { return kindName(info.param); });

// Average acceleration on an undamped spring: θ_n = θ0 cos(nφ), tan(φ/2) = ωh/2, energy exact.
TEST(Newmark, SpringPeriodAndEnergyConservation) {
  const double I = sjmInertia, k = 1e-4, theta0 = 0.1;
  const double w = std::sqrt(k / I);
  const double period = 2.0 * std::numbers::pi / w;
  const int perPeriod = 100, periods = 50;
  const double h = period / perPeriod;
  const double phi = 2.0 * std::atan(w * h / 2.0);
  NewmarkIntegrator newmark;
  HingeSystem system({freeBody(I, k)});
  system.setWindow(0.0, periods * period, {0.0}, {0.0});
  newmark.init(system);
  std::vector<BodyState> x{BodyState{theta0, 0.0, 0.0, StopSide::None}};
  const double e0 = 0.5 * k * theta0 * theta0;
  double t = 0.0, worstEnergy = 0.0, worstDiscrete = 0.0, previous = theta0;
  std::vector<double> upCrossings;
  for (int n = 1; n <= perPeriod * periods; ++n) {
    const double tBefore = t;
    newmark.step(x, t, h);
    const double e = 0.5 * I * x[0].omega * x[0].omega + 0.5 * k * x[0].theta * x[0].theta;
    worstEnergy = std::max(worstEnergy, std::abs(e - e0) / e0);
    worstDiscrete = std::max(worstDiscrete, std::abs(x[0].theta - theta0 * std::cos(n * phi)));
    if (previous < 0.0 && x[0].theta >= 0.0)
      upCrossings.push_back(tBefore + h * (-previous) / (x[0].theta - previous));
    previous = x[0].theta;
  }
  report("max_relative_energy_drift", worstEnergy);
  EXPECT_LT(worstEnergy, 1e-12);
  EXPECT_LT(worstDiscrete, 1e-11);
  ASSERT_GE(upCrossings.size(), 40u);
  const double measured = (upCrossings.back() - upCrossings.front()) / (upCrossings.size() - 1);
  const double discrete = 2.0 * std::numbers::pi * h / phi;
  EXPECT_NEAR(measured / discrete, 1.0, 1e-6);
  // Period elongation of the trapezoidal rule: (ωh)²/12 to leading order.
  const double elongation = measured / period - 1.0;
  report("period_elongation", elongation);
  report("period_elongation_predicted", (w * h) * (w * h) / 12.0);
  EXPECT_NEAR(elongation / ((w * h) * (w * h) / 12.0), 1.0, 0.02);
}

// Errors at t = T for h, h/2, h/4, h/8 on a forced damped spring give an order of 2.
TEST(Newmark, SecondOrderConvergence) {
  NewmarkIntegrator newmark;
  expectSecondOrderOnForcedSpring(newmark);
}

// β = 0.3025, γ = 0.6 damps numerically: the free spring's energy decays, unlike average acceleration.
TEST(Newmark, DissipativeParametersDampEnergy) {
  const double I = sjmInertia, k = 1e-4;
  const double period = 2.0 * std::numbers::pi * std::sqrt(I / k);
  NewmarkIntegrator dissipative(0.3025, 0.6);
  const BodyState end = integrate(dissipative, freeBody(I, k), 0.1, 0.0, 0.0, 0.0, 10 * period, 200);
  const double e = 0.5 * I * end.omega * end.omega + 0.5 * k * end.theta * end.theta;
  EXPECT_LT(e, 0.9 * 0.5 * k * 0.01);
  EXPECT_THROW(NewmarkIntegrator(0.1, 0.5), fsi::Error);
  EXPECT_THROW(NewmarkIntegrator(0.25, 0.4), fsi::Error);
}

// CVODE on a free spring: the period and amplitude match the closed form cos(ωt) to its tolerance.
TEST(Cvode, SpringMatchesCosine) {
  const double I = sjmInertia, k = 1e-4, theta0 = 0.1;
  const double w = std::sqrt(k / I);
  const double T = 10.0 * 2.0 * std::numbers::pi / w;
  auto cvode = makeIntegrator(Kind::Cvode, 1e-9);
  double worst = 0.0;
  integrate(*cvode, freeBody(I, k), theta0, 0.0, 0.0, 0.0, T, 500, [&](int, const BodyState& s, double t) {
    worst = std::max(worst, std::abs(s.theta - theta0 * std::cos(w * t)));
  });
  report("max_theta_error_rad", worst);
  EXPECT_LT(worst, 1e-6 * theta0);
}

// The CVODE error follows its tolerance: 100 times smaller rtol gives a much smaller error.
TEST(Cvode, ErrorTracksTolerance) {
  const double I = sjmInertia, k = 1e-4, c = 2.0 * 0.05 * std::sqrt(k * I);
  const Oscillator exact{I, k, c, 0.0, 1e-6, 2e-4, 0.05, 1.0};
  const double T = 0.1;
  std::vector<double> rtols{1e-5, 1e-7, 1e-9}, errors;
  for (double rtol : rtols) {
    auto cvode = makeIntegrator(Kind::Cvode, rtol);
    const BodyState end = integrate(*cvode, freeBody(I, k, c), exact.theta0, exact.omega0, exact.a,
                                    exact.a + exact.b * T, T, 100);
    errors.push_back(std::abs(end.theta - exact.theta(T)));
  }
  for (std::size_t i = 0; i < rtols.size(); ++i) {
    report("error_rtol_" + std::to_string(i), errors[i]);
    EXPECT_LT(errors[i], 1e3 * rtols[i] * std::abs(exact.theta(T))) << "rtol " << rtols[i];
  }
  for (std::size_t i = 1; i < rtols.size(); ++i) {
    const double ratio = errors[i - 1] / errors[i];
    EXPECT_GT(ratio, 10.0) << "rtol " << rtols[i - 1] << " -> " << rtols[i] << ": " << errors[i - 1] << " -> "
                           << errors[i];
  }
}

// Adams-Moulton also integrates the parabola.
TEST(Cvode, AdamsConstantMoment) {
  const double I = sjmInertia, M = 1e-6, T = 0.02;
  CvodeOptions options;
  options.method = CvodeMethod::Adams;
  options.relTol = 1e-10;
  options.absTol = 1e-12;
  CvodeIntegrator adams(options);
  const BodyState end = integrate(adams, freeBody(I), 0.5, 1.0, M, M, T, 10);
  EXPECT_NEAR(end.theta, 0.5 + T + M * T * T / (2 * I), 1e-9);
  EXPECT_NEAR(end.omega, 1.0 + M * T / I, 1e-8);
  EXPECT_NE(adams.name().find("adams"), std::string::npos);
}

} // namespace
} // namespace fsi::structure::test
