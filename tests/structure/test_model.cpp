// HingedValveModel: windows, save/restore, accepted events, and a full opening/closing cycle
// compared with its closed form and between the two integrators.

#include "StructureTestSupport.hpp"
#include "common/Config.hpp"
#include "structure/HingedValveModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace fsi::structure::test {
namespace {

std::unique_ptr<StructureModel> bileaflet(Kind kind) {
  const std::string integrator = kind == Kind::Newmark ? "newmark" : "cvode";
  return makeStructureModel(common::Config::fromString("[structure]\nintegrator = \"" + integrator + "\"\n"));
}

/// The cycle: M(t) = M0 sin(2π (t − ts) / P) on both leaflets of the default bileaflet valve,
/// windows of dt; the leaflets are held closed until ts, a window boundary.
constexpr double M0 = 1e-5, P = 0.3, ts = 0.01, dt = 1e-4;
constexpr int windows = 3000;
double cycleMoment(double t) { return M0 * std::sin(2.0 * std::numbers::pi * (t - ts) / P); }

/// Time after leaving a stop at rest, under |M| = M0 sin(w τ), to sweep 60°: the root of
/// (M0/I)(τ/w − sin(wτ)/w²) = Δθ.
double sweepTime() {
  const double w = 2.0 * std::numbers::pi / P, dTheta = 60.0 * degree;
  double lo = 0.0, hi = P / 2;
  for (int k = 0; k < 200; ++k) {
    const double tau = 0.5 * (lo + hi);
    ((M0 / sjmInertia) * (tau / w - std::sin(w * tau) / (w * w)) < dTheta ? lo : hi) = tau;
  }
  return 0.5 * (lo + hi);
}

struct CycleRun {
  std::vector<std::vector<BodyState>> states; // after each window
  std::vector<StopEvent> events;
};

/// Runs the cycle; with `repeat`, every window is first advanced under other moments, restored and
/// advanced again under the real ones (as a coupling iteration would), checking bit-identity.
CycleRun runCycle(StructureModel& model, bool repeat) {
  CycleRun run;
  for (int k = 0; k < windows; ++k) {
    const double t = k * dt, m = cycleMoment((k + 1) * dt);
    model.saveState();
    if (repeat) {
      model.advance(t, dt, {m, m});
      const auto first = model.state();
      model.restoreState();
      model.advance(t, dt, {-2.0 * m + 1e-6, 3.0 * m});
      model.restoreState();
      model.advance(t, dt, {m, m});
      const auto again = model.state();
      for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].theta, again[i].theta) << "window " << k;
        EXPECT_EQ(first[i].omega, again[i].omega) << "window " << k;
        EXPECT_EQ(first[i].alpha, again[i].alpha) << "window " << k;
        EXPECT_EQ(first[i].stop, again[i].stop) << "window " << k;
      }
    } else {
      model.advance(t, dt, {m, m});
    }
    model.accept();
    run.states.push_back(model.state());
    for (auto& e : model.takeEvents()) run.events.push_back(e);
  }
  return run;
}

class Cycle : public ::testing::TestWithParam<Kind> {};

// Opening and closing against the closed form: release from closed at ts, open impact at ts + τ,
// release from open at ts + P/2 (moment reversal), closed impact at ts + P/2 + τ; both leaflets.
// The remaining difference comes from the integrators and the piecewise-linear window moments.
TEST_P(Cycle, OpeningAndClosingMatchClosedForm) {
  auto model = bileaflet(GetParam());
  const CycleRun run = runCycle(*model, false);
  const double tau = sweepTime();
  ASSERT_EQ(run.events.size(), 8u);
  const double tol = 5e-8; // measured: Newmark 1.1e-8 s, CVODE 6.2e-9 s
  double worst = 0.0;
  const std::vector<std::pair<double, StopSide>> expected{
      {ts, StopSide::Closed}, {ts + tau, StopSide::Open}, {ts + P / 2, StopSide::Open},
      {ts + P / 2 + tau, StopSide::Closed}};
  for (std::size_t j = 0; j < expected.size(); ++j) {
    for (std::size_t b = 0; b < 2; ++b) {
      const StopEvent& e = run.events[2 * j + b];
      EXPECT_EQ(e.body, b == 0 ? "left" : "right");
      EXPECT_EQ(e.stop, expected[j].second) << "event " << j;
      EXPECT_EQ(e.release, j % 2 == 0) << "event " << j;
      EXPECT_NEAR(e.time, expected[j].first, tol) << "event " << j;
      worst = std::max(worst, std::abs(e.time - expected[j].first));
    }
  }
  report("max_event_time_error_s", worst);
  // Mirror symmetry: the two leaflets under the same moment move identically.
  for (const auto& s : run.states) {
    EXPECT_EQ(s[0].theta, s[1].theta);
    EXPECT_EQ(s[0].omega, s[1].omega);
  }
  EXPECT_EQ(run.states.back()[0].stop, StopSide::Closed);
}

// Repeating every window from its saved state gives bit-identical states and the same events.
TEST_P(Cycle, RepeatedWindowsAreBitIdentical) {
  auto plain = bileaflet(GetParam());
  auto repeated = bileaflet(GetParam());
  const CycleRun a = runCycle(*plain, false);
  const CycleRun b = runCycle(*repeated, true);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t j = 0; j < a.events.size(); ++j) {
    EXPECT_EQ(a.events[j].time, b.events[j].time);
    EXPECT_EQ(a.events[j].impactVelocity, b.events[j].impactVelocity);
    EXPECT_EQ(a.events[j].stop, b.events[j].stop);
  }
  for (std::size_t k = 0; k < a.states.size(); ++k)
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(a.states[k][i].theta, b.states[k][i].theta);
      EXPECT_EQ(a.states[k][i].omega, b.states[k][i].omega);
    }
}

INSTANTIATE_TEST_SUITE_P(Integrators, Cycle, ::testing::Values(Kind::Newmark, Kind::Cvode),
                         [](const auto& info) { return kindName(info.param); });

// Newmark (one step per window) and CVODE (rtol 1e-8) agree on the cycle: angles within 3e-6 rad,
// event times within 1e-7 s (measured 7.5e-7 rad and 1.8e-8 s).
TEST(Cycle, NewmarkAndCvodeAgree) {
  auto newmark = bileaflet(Kind::Newmark);
  auto cvode = bileaflet(Kind::Cvode);
  const CycleRun a = runCycle(*newmark, false);
  const CycleRun b = runCycle(*cvode, false);
  double worstTheta = 0.0, worstEvent = 0.0;
  for (std::size_t k = 0; k < a.states.size(); ++k)
    worstTheta = std::max(worstTheta, std::abs(a.states[k][0].theta - b.states[k][0].theta));
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t j = 0; j < a.events.size(); ++j) {
    EXPECT_EQ(a.events[j].stop, b.events[j].stop);
    EXPECT_EQ(a.events[j].release, b.events[j].release);
    worstEvent = std::max(worstEvent, std::abs(a.events[j].time - b.events[j].time));
  }
  report("max_theta_difference_rad", worstTheta);
  report("max_event_time_difference_s", worstEvent);
  EXPECT_LT(worstTheta, 3e-6);
  EXPECT_LT(worstEvent, 1e-7);
}

std::unique_ptr<HingedValveModel> freeLeaflet(Kind kind, double theta0, double omega0) {
  HingeBody b;
  b.name = "leaflet";
  b.inertia = sjmInertia;
  b.closedAngle = 24.0 * degree;
  b.openAngle = 84.0 * degree;
  return std::make_unique<HingedValveModel>(std::vector<HingeBody>{b}, std::vector<double>{theta0},
                                            std::vector<double>{omega0}, makeIntegrator(kind));
}

class Windows : public ::testing::TestWithParam<Kind> {};

// First window: constant moment; second: linear from the accepted end moment to the new one.
// ω is the integral of M/I, which the trapezoidal rule (Newmark) integrates exactly.
TEST_P(Windows, MomentIsLinearFromTheAcceptedValue) {
  auto model = freeLeaflet(GetParam(), 50.0 * degree, 0.0);
  const double m1 = 2e-6, m2 = -1e-6, h = 1e-3;
  model->saveState();
  model->advance(0.0, h, {m1});
  model->accept();
  const double w1 = m1 * h / sjmInertia;
  const double tol = GetParam() == Kind::Newmark ? 1e-12 : 1e-7;
  EXPECT_NEAR(model->state()[0].omega, w1, tol * std::abs(w1));
  model->saveState();
  model->advance(h, h, {-5e-6}); // not accepted: discarded
  model->restoreState();
  model->advance(h, h, {m2});
  model->accept();
  const double w2 = w1 + 0.5 * (m1 + m2) * h / sjmInertia;
  EXPECT_NEAR(model->state()[0].omega, w2, tol * std::abs(w1));
  EXPECT_NEAR(model->state()[0].alpha, m2 / sjmInertia, 1e-9 * std::abs(m2 / sjmInertia));
  EXPECT_DOUBLE_EQ(model->time(), 2 * h);
}

// An impact found in an advance that is then restored and repeated without it is not reported.
TEST_P(Windows, EventsOfRestoredWindowsAreDiscarded) {
  auto model = freeLeaflet(GetParam(), 83.0 * degree, 1.0);
  model->saveState();
  model->advance(0.0, 0.05, {1e-6}); // reaches the open stop
  ASSERT_EQ(model->state()[0].stop, StopSide::Open);
  model->restoreState();
  EXPECT_EQ(model->state()[0].theta, 83.0 * degree);
  model->advance(0.0, 0.05, {-1e-6}); // turns back before the stop
  EXPECT_EQ(model->state()[0].stop, StopSide::None);
  EXPECT_TRUE(model->takeEvents().empty()); // not accepted yet
  model->accept();
  EXPECT_TRUE(model->takeEvents().empty());
  // Accepted events are reported once.
  model->saveState();
  model->advance(0.05, 0.05, {5e-6});
  model->accept();
  model->saveState();
  model->advance(0.1, 0.05, {5e-6});
  model->accept();
  const auto events = model->takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].stop, StopSide::Open);
  EXPECT_TRUE(model->takeEvents().empty());
}

// Calls out of sequence are refused with fsi::Error.
TEST_P(Windows, MisuseIsRefused) {
  auto model = freeLeaflet(GetParam(), 50.0 * degree, 0.0);
  EXPECT_THROW(model->restoreState(), fsi::Error);
  EXPECT_THROW(model->accept(), fsi::Error);
  EXPECT_THROW(model->advance(0.0, 1e-3, {1.0, 2.0}), fsi::Error);
  EXPECT_THROW(model->advance(0.0, 0.0, {1e-6}), fsi::Error);
  EXPECT_THROW(model->advance(0.0, 1e-3, {std::nan("")}), fsi::Error);
  model->saveState();
  model->advance(0.0, 1e-3, {1e-6});
  EXPECT_THROW(model->advance(0.0, 1e-3, {1e-6}), fsi::Error); // already at t = 1e-3
  model->restoreState();
  EXPECT_NO_THROW(model->advance(0.0, 1e-3, {1e-6}));
  EXPECT_THROW(HingedValveModel({}, {}, {}, makeIntegrator(GetParam())), fsi::Error);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Windows, ::testing::Values(Kind::Newmark, Kind::Cvode),
                         [](const auto& info) { return kindName(info.param); });

} // namespace
} // namespace fsi::structure::test
