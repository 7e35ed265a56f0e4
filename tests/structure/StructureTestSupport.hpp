#pragma once
/// \file StructureTestSupport.hpp
/// Helpers shared by the structure tests: integrator choice and closed-form oscillator solutions.

#include "common/Error.hpp"
#include "structure/CvodeIntegrator.hpp"
#include "structure/HingeSystem.hpp"
#include "structure/NewmarkIntegrator.hpp"
#include "structure/TimeIntegrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace fsi::structure::test {

/// St. Jude Medical HP 27 mm leaflet inertia [kg m^2].
inline constexpr double sjmInertia = 9.51e-9;
/// Degrees to radians [rad/deg].
inline constexpr double degree = 3.14159265358979323846 / 180.0;

/// Which integrator a parametrised test uses.
enum class Kind { Newmark, Cvode };

/// Name of a kind, for test names.
inline std::string kindName(Kind kind) { return kind == Kind::Newmark ? "Newmark" : "Cvode"; }

/// Average-acceleration Newmark or CVODE BDF with the given relative tolerance.
inline std::unique_ptr<TimeIntegrator> makeIntegrator(Kind kind, double rtol = 1e-8) {
  if (kind == Kind::Newmark) return std::make_unique<NewmarkIntegrator>(0.25, 0.5);
  CvodeOptions options;
  options.relTol = rtol;
  options.absTol = rtol * 1e-2;
  return std::make_unique<CvodeIntegrator>(options);
}

/// Records a measured figure in the test report (--gtest_output=xml) and prints it.
inline void report(const std::string& key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  ::testing::Test::RecordProperty(key, text);
  std::printf("  [measured] %s = %s\n", key.c_str(), text);
}

/// A body whose stops (±10 rad) are never reached.
inline HingeBody freeBody(double inertia, double spring = 0.0, double damping = 0.0) {
  HingeBody b;
  b.name = "body";
  b.inertia = inertia;
  b.closedAngle = -10.0;
  b.openAngle = 10.0;
  b.spring = spring;
  b.restAngle = 0.0;
  b.damping = damping;
  return b;
}

/// Closed-form solution of I θ'' + c θ' + k (θ − θ_rest) = a + b t, underdamped, from (θ0, ω0) at t = 0.
struct Oscillator {
  double inertia, spring, damping, rest, a, b, theta0, omega0;

  /// Particular solution p(t) (offset from the rest angle) and its derivative.
  double p(double t) const { return (a + b * t) / spring - damping * b / (spring * spring); }
  double natural() const { return std::sqrt(spring / inertia); }
  double sigma() const { return damping / (2.0 * inertia); }
  double damped() const { return std::sqrt(natural() * natural() - sigma() * sigma()); }
  double coefA() const { return theta0 - rest - p(0.0); }
  double coefB() const { return (omega0 - b / spring + sigma() * coefA()) / damped(); }

  /// θ(t) [rad].
  double theta(double t) const {
    const double wd = damped();
    return rest + p(t) + std::exp(-sigma() * t) * (coefA() * std::cos(wd * t) + coefB() * std::sin(wd * t));
  }
  /// ω(t) [rad/s].
  double omega(double t) const {
    const double wd = damped(), s = sigma(), A = coefA(), B = coefB();
    return b / spring +
           std::exp(-s * t) * ((-s * A + wd * B) * std::cos(wd * t) + (-s * B - wd * A) * std::sin(wd * t));
  }
};

/// Integrates one body from t = 0 in n equal steps up to tEnd, with the window [0, tEnd] under a
/// moment linear from m0 to m1; calls `each(step index, state, t)` after every step.
template <class Each>
inline BodyState integrate(TimeIntegrator& integrator, const HingeBody& body, double theta0, double omega0, double m0,
                    double m1, double tEnd, int n, Each&& each) {
  HingeSystem system({body});
  system.setWindow(0.0, tEnd, {m0}, {m1});
  integrator.init(system);
  // the acceleration of the equation of motion at t = 0 (carried by generalized-alpha)
  const double alpha0 = (m0 - body.spring * (theta0 - body.restAngle) - body.damping * omega0) / body.inertia;
  std::vector<BodyState> x{BodyState{theta0, omega0, alpha0, StopSide::None}};
  double t = 0.0;
  const double h = tEnd / n;
  for (int k = 1; k <= n; ++k) {
    const double target = k == n ? tEnd : k * h;
    integrator.step(x, t, target - t);
    each(k, x[0], t);
  }
  EXPECT_TRUE(system.takeEvents().empty());
  return x[0];
}

template <class... A> inline BodyState integrate(TimeIntegrator& integrator, const HingeBody& body, A... args) {
  return integrate(integrator, body, args..., [](int, const BodyState&, double) {});
}

/// Errors at t = T = 0.1 s for h, h/2, h/4, h/8 on a forced damped spring (damping ratio 0.05)
/// integrated by `integrator`; expects an order of 2 (1.9 to 2.1) at every refinement.
inline void expectSecondOrderOnForcedSpring(TimeIntegrator& integrator) {
  const double I = sjmInertia, k = 1e-4, c = 2.0 * 0.05 * std::sqrt(k * I);
  const Oscillator exact{I, k, c, 0.0, 1e-6, 2e-4, 0.05, 1.0};
  const double T = 0.1;
  std::vector<double> errors;
  for (int n : {100, 200, 400, 800}) {
    const BodyState end =
        integrate(integrator, freeBody(I, k, c), exact.theta0, exact.omega0, exact.a, exact.a + exact.b * T, T, n);
    errors.push_back(std::abs(end.theta - exact.theta(T)));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    report("order_" + std::to_string(i), order);
    EXPECT_GE(order, 1.9) << "refinement " << i << ": errors " << errors[i - 1] << " -> " << errors[i];
    EXPECT_LE(order, 2.1) << "refinement " << i << ": errors " << errors[i - 1] << " -> " << errors[i];
  }
}

} // namespace fsi::structure::test
