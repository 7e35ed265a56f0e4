// The stop law with both integrators: impact located inside the step, hold, release, restitution.

#include "StructureTestSupport.hpp"
#include "structure/HingedValveModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

namespace fsi::structure::test {
namespace {

/// One SJM HP 27 leaflet (24°..84°) with optional spring, restitution.
HingeBody leaflet(double restitution = 0.0) {
  HingeBody b;
  b.name = "leaflet";
  b.inertia = sjmInertia;
  b.closedAngle = 24.0 * degree;
  b.openAngle = 84.0 * degree;
  b.restAngle = b.closedAngle;
  b.restitution = restitution;
  return b;
}

/// Runs `windows` windows of length dt from t = 0, the end moment of window k being moment(t_k);
/// returns every accepted event and calls `each(state, t)` after each window.
std::vector<StopEvent> drive(HingedValveModel& model, double dt, int windows,
                             const std::function<double(double)>& moment,
                             const std::function<void(const BodyState&, double)>& each = {}) {
  std::vector<StopEvent> events;
  for (int k = 0; k < windows; ++k) {
    const double t = k * dt;
    model.saveState();
    model.advance(t, dt, {moment((k + 1) * dt)});
    model.accept();
    for (auto& e : model.takeEvents()) events.push_back(e);
    if (each) each(model.state()[0], (k + 1) * dt);
  }
  return events;
}

class Stops : public ::testing::TestWithParam<Kind> {
protected:
  std::unique_ptr<HingedValveModel> make(const HingeBody& body, double theta0, double omega0 = 0.0) {
    return std::make_unique<HingedValveModel>(std::vector<HingeBody>{body}, std::vector<double>{theta0},
                                              std::vector<double>{omega0}, makeIntegrator(GetParam()));
  }
  /// Newmark is exact under a constant moment; CVODE (rtol 1e-8, restarted at every window) is
  /// measured at ~4e-9 t.
  double timeTol(double t) const { return GetParam() == Kind::Newmark ? 1e-13 * t : 4e-8 * t; }
};

// Released at t = 0 under a constant opening moment; reaches the open stop at t = sqrt(2 I Δθ / M).
TEST_P(Stops, ImpactInstantLocatedInsideTheStep) {
  const HingeBody body = leaflet();
  const double M = 1e-6, dt = 1e-3, dTheta = body.openAngle - body.closedAngle;
  auto model = make(body, body.closedAngle);
  ASSERT_EQ(model->state()[0].stop, StopSide::Closed);
  const auto events = drive(*model, dt, 150, [&](double) { return M; });
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events[0].release);
  EXPECT_EQ(events[0].stop, StopSide::Closed);
  EXPECT_EQ(events[0].time, 0.0);
  const double tImpact = std::sqrt(2.0 * sjmInertia * dTheta / M);
  const double wImpact = std::sqrt(2.0 * M * dTheta / sjmInertia);
  ASSERT_GT(std::abs(tImpact / dt - std::round(tImpact / dt)), 0.1) << "the impact must fall inside a step";
  EXPECT_FALSE(events[1].release);
  EXPECT_EQ(events[1].stop, StopSide::Open);
  EXPECT_EQ(events[1].body, "leaflet");
  report("impact_time_error_s", events[1].time - tImpact);
  EXPECT_NEAR(events[1].time, tImpact, timeTol(tImpact));
  EXPECT_NEAR(events[1].impactVelocity, wImpact, GetParam() == Kind::Newmark ? 1e-12 * wImpact : 4e-8 * wImpact);
  const BodyState end = model->state()[0];
  EXPECT_EQ(end.theta, body.openAngle);
  EXPECT_EQ(end.omega, 0.0);
  EXPECT_EQ(end.alpha, 0.0);
  EXPECT_EQ(end.stop, StopSide::Open);
}

// Held at the closed stop while the moment pushes into it; a body arriving stays after the impact.
TEST_P(Stops, HoldWhileMomentPushesIntoTheStop) {
  const HingeBody body = leaflet();
  auto held = make(body, body.closedAngle);
  const auto none = drive(*held, 1e-3, 50, [](double t) { return -1e-6 * (1.0 + t); }, [&](const BodyState& s, double) {
    EXPECT_EQ(s.theta, body.closedAngle);
    EXPECT_EQ(s.omega, 0.0);
    EXPECT_EQ(s.alpha, 0.0);
    EXPECT_EQ(s.stop, StopSide::Closed);
  });
  EXPECT_TRUE(none.empty());

  // Closing at 2 rad/s from 30° under a closing moment: one impact, then held, ω never into the stop.
  auto closing = make(body, 30.0 * degree, -2.0);
  const double M = -1e-6;
  const double d = 6.0 * degree, a = M / sjmInertia; // d = 2 t + |a| t²/2
  const double tImpact = (-2.0 + std::sqrt(4.0 + 2.0 * std::abs(a) * d)) / std::abs(a);
  int atStop = 0;
  const auto events = drive(*closing, 1e-3, 200, [&](double) { return M; }, [&](const BodyState& s, double) {
    EXPECT_GE(s.theta, body.closedAngle);
    if (s.theta == body.closedAngle) {
      ++atStop;
      EXPECT_GE(s.omega, 0.0);
      EXPECT_EQ(s.stop, StopSide::Closed);
    }
  });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].stop, StopSide::Closed);
  EXPECT_FALSE(events[0].release);
  report("impact_time_error_s", events[0].time - tImpact);
  EXPECT_NEAR(events[0].time, tImpact, timeTol(tImpact));
  EXPECT_NEAR(events[0].impactVelocity, -2.0 - std::abs(a) * tImpact, 1e-7);
  EXPECT_GT(atStop, 100);
}

// The moment goes linearly from −M0 to +M0 over the second window: release exactly at its middle.
TEST_P(Stops, ReleaseWhenTheMomentReverses) {
  const HingeBody body = leaflet();
  const double M0 = 1e-6, dt = 1e-3;
  auto model = make(body, body.closedAngle);
  model->saveState();
  model->advance(0.0, dt, {-M0});
  model->accept();
  EXPECT_TRUE(model->takeEvents().empty());
  model->saveState();
  model->advance(dt, dt, {M0});
  model->accept();
  const auto events = model->takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].release);
  EXPECT_EQ(events[0].stop, StopSide::Closed);
  EXPECT_EQ(events[0].impactVelocity, 0.0);
  report("release_time_error_s", events[0].time - 1.5 * dt);
  EXPECT_NEAR(events[0].time, 1.5 * dt, 1e-15);
  // After release: α = s τ / I with s = 2 M0 / dt, so ω(τ) = s τ² / (2 I) at τ = dt/2.
  const BodyState s = model->state()[0];
  const double slope = 2.0 * M0 / dt, tau = 0.5 * dt;
  EXPECT_EQ(s.stop, StopSide::None);
  EXPECT_GT(s.theta, body.closedAngle);
  const double omegaExact = slope * tau * tau / (2.0 * sjmInertia); // trapezoidal rule: exact for Newmark
  EXPECT_NEAR(s.omega, omegaExact, (GetParam() == Kind::Newmark ? 1e-9 : 1e-5) * omegaExact);
  EXPECT_NEAR(s.alpha, slope * tau / sjmInertia, 1e-9 * slope * tau / sjmInertia);
}

// A spring preloading the leaflet open by M0 is part of the net moment that decides the release.
TEST_P(Stops, ReleaseAccountsForTheSpring) {
  HingeBody body = leaflet();
  const double M0 = 1e-6, dt = 1e-3;
  body.restAngle = 30.0 * degree;
  body.spring = M0 / (6.0 * degree); // spring moment at the closed stop: +M0 (opening)
  auto model = make(body, body.closedAngle);
  model->saveState();
  model->advance(0.0, dt, {-2.0 * M0});
  model->accept();
  model->saveState();
  model->advance(dt, dt, {0.0});
  model->accept();
  const auto events = model->takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].release);
  EXPECT_NEAR(events[0].time, 1.5 * dt, 1e-15);
}

// Restitution e: each rebound leaves at −e times the impact velocity; under a constant moment the
// body returns with the same speed after 2 e ω / α, until the rebound is slower than the threshold.
TEST_P(Stops, RestitutionRebounds) {
  const double e = 0.5, M = 1e-6;
  const HingeBody body = leaflet(e);
  auto model = make(body, body.closedAngle);
  const auto events = drive(*model, 1e-3, 600, [&](double) { return M; });
  const double alpha = M / sjmInertia;
  const double w1 = std::sqrt(2.0 * M * (body.openAngle - body.closedAngle) / sjmInertia);
  int expectedImpacts = 1; // the last impact is the first whose rebound would be slower than the threshold
  for (double w = w1; e * w >= body.minReboundOmega; w *= e) ++expectedImpacts;
  ASSERT_EQ(events.size(), 1u + expectedImpacts); // the release at t = 0, then the impacts
  double t = std::sqrt(2.0 * sjmInertia * (body.openAngle - body.closedAngle) / M), w = w1;
  // Newmark: exact under a constant moment; CVODE: errors measured at 2.4e-7 t and 2e-7 w1.
  const double relTol = GetParam() == Kind::Newmark ? 1e-10 : 2e-6;
  double worstTime = 0.0, worstOmega = 0.0;
  for (int i = 1; i <= expectedImpacts; ++i) {
    const StopEvent& ev = events[i];
    EXPECT_FALSE(ev.release);
    EXPECT_EQ(ev.stop, StopSide::Open);
    EXPECT_NEAR(ev.time, t, relTol * t) << "impact " << i;
    EXPECT_NEAR(ev.impactVelocity, w, relTol * w1) << "impact " << i;
    worstTime = std::max(worstTime, std::abs(ev.time - t));
    worstOmega = std::max(worstOmega, std::abs(ev.impactVelocity - w));
    t += 2.0 * e * w / alpha;
    w *= e;
  }
  report("max_bounce_time_error_s", worstTime);
  report("max_bounce_velocity_error_rad_per_s", worstOmega);
  const BodyState end = model->state()[0];
  EXPECT_EQ(end.stop, StopSide::Open);
  EXPECT_EQ(end.theta, body.openAngle);
  EXPECT_EQ(end.omega, 0.0);
}

// Pseudo-random moments switching sign every 0.2 s on two leaflets (with rebounds, a spring or a
// damper): θ stays within the stops, ω never points into the stop the body lies on, held bodies
// report ω = α = 0, and repeating each window gives the same state bit for bit.
TEST_P(Stops, RandomMomentsKeepTheInvariants) {
  for (unsigned seed = 0; seed < 4; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    HingeBody body = leaflet(seed == 0 ? 0.0 : 0.3 * seed);
    body.spring = seed == 2 ? 1e-5 : 0.0;
    body.restAngle = 50.0 * degree;
    body.damping = seed == 3 ? 1e-7 : 0.0;
    HingedValveModel model({body, body}, {body.closedAngle, 60.0 * degree}, {0.0, 3.0}, makeIntegrator(GetParam()));
    const double dt = 2e-3;
    int events = 0;
    for (int k = 0; k < 300; ++k) {
      const double m = (k % 100 < 50 ? 1.0 : -1.0) * 1e-5 * (0.5 + 0.5 * u(rng)) + 2e-6 * u(rng);
      model.saveState();
      model.advance(k * dt, dt, {m, -m});
      const auto first = model.state();
      model.restoreState();
      model.advance(k * dt, dt, {m, -m});
      const auto again = model.state();
      for (std::size_t i = 0; i < 2; ++i) {
        const BodyState& st = first[i];
        ASSERT_EQ(st.theta, again[i].theta) << "seed " << seed << " window " << k;
        ASSERT_EQ(st.omega, again[i].omega) << "seed " << seed << " window " << k;
        ASSERT_GE(st.theta, body.closedAngle) << "seed " << seed << " window " << k;
        ASSERT_LE(st.theta, body.openAngle) << "seed " << seed << " window " << k;
        if (st.theta == body.closedAngle) {
          ASSERT_GE(st.omega, 0.0) << "seed " << seed << " window " << k;
        }
        if (st.theta == body.openAngle) {
          ASSERT_LE(st.omega, 0.0) << "seed " << seed << " window " << k;
        }
        if (st.stop != StopSide::None) {
          ASSERT_EQ(st.omega, 0.0);
          ASSERT_EQ(st.alpha, 0.0);
        }
      }
      model.accept();
      events += static_cast<int>(model.takeEvents().size());
    }
    EXPECT_GE(events, 4) << "seed " << seed; // both leaflets open and close at least once
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, Stops, ::testing::Values(Kind::Newmark, Kind::Cvode),
                         [](const auto& info) { return kindName(info.param); });

// The stop law itself: rebound velocity, inelastic threshold, hold or leave after an inelastic impact.
TEST(StopLaw, ImpactAndReleaseRules) {
  HingeBody body = leaflet(0.4);
  body.minReboundOmega = 0.1;
  HingeSystem system({body});
  system.setWindow(0.0, 1.0, {1e-6}, {1e-6});
  const BodyState rebound = system.impact(0, StopSide::Open, 0.25, 3.0);
  EXPECT_EQ(rebound.omega, -0.4 * 3.0);
  EXPECT_EQ(rebound.theta, body.openAngle);
  EXPECT_EQ(rebound.stop, StopSide::None);
  const BodyState slow = system.impact(0, StopSide::Open, 0.5, 0.2); // rebound 0.08 < 0.1
  EXPECT_EQ(slow.omega, 0.0);
  EXPECT_EQ(slow.stop, StopSide::Open);
  const BodyState leaves = system.impact(0, StopSide::Closed, 0.75, -0.2); // opening moment: not held
  EXPECT_EQ(leaves.omega, 0.0);
  EXPECT_EQ(leaves.stop, StopSide::None);
  EXPECT_GT(leaves.alpha, 0.0);
  const auto events = system.takeEvents();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].impactVelocity, 3.0);
  EXPECT_EQ(events[2].stop, StopSide::Closed);
  EXPECT_TRUE(system.takeEvents().empty());
  // Release time of a held body: the root of the linear net moment, or +inf.
  system.setWindow(0.0, 1.0, {-1e-6}, {3e-6});
  const double closedRelease = system.releaseTime(0, StopSide::Closed, 0.0, 1.0);
  EXPECT_NEAR(closedRelease, 0.25, 1e-15);
  EXPECT_TRUE(system.pushedAway(0, StopSide::Closed, closedRelease));
  EXPECT_TRUE(std::isinf(system.releaseTime(0, StopSide::Open, 0.5, 1.0)));
  EXPECT_EQ(system.releaseTime(0, StopSide::Open, 0.0, 0.2), 0.0);
  EXPECT_THROW(system.initialState(0, body.closedAngle, -1.0), fsi::Error);
  EXPECT_THROW(system.initialState(0, body.openAngle + 0.1, 0.0), fsi::Error);
  EXPECT_EQ(system.initialState(0, body.openAngle, 0.0).stop, StopSide::Open);
}

} // namespace
} // namespace fsi::structure::test
