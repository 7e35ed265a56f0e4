#include "structure/HingeSystem.hpp"

#include "common/Error.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace fsi::structure {

namespace {

/// +1 when "away from the stop" is the opening direction (closed stop), −1 for the open stop.
double awaySign(StopSide side) {
  assert(side != StopSide::None);
  return side == StopSide::Closed ? 1.0 : -1.0;
}

} // namespace

HingeSystem::HingeSystem(std::vector<HingeBody> bodies) : bodies_(std::move(bodies)) {
  FSI_CHECK(!bodies_.empty(), "a hinged structure needs at least one body");
  for (const auto& b : bodies_) {
    FSI_CHECK(std::isfinite(b.inertia) && b.inertia > 0.0, "body ", b.name, ": inertia = ", b.inertia,
              " kg m^2 must be > 0");
    FSI_CHECK(std::isfinite(b.closedAngle) && std::isfinite(b.openAngle) && b.closedAngle < b.openAngle,
              "body ", b.name, ": the closed stop (", b.closedAngle, " rad) must lie below the open stop (",
              b.openAngle, " rad)");
    FSI_CHECK(std::isfinite(b.spring) && b.spring >= 0.0, "body ", b.name, ": spring = ", b.spring,
              " N m/rad must be >= 0");
    FSI_CHECK(std::isfinite(b.restAngle), "body ", b.name, ": the rest angle must be finite");
    FSI_CHECK(std::isfinite(b.damping) && b.damping >= 0.0, "body ", b.name, ": damping = ", b.damping,
              " N m s/rad must be >= 0");
    FSI_CHECK(b.restitution >= 0.0 && b.restitution < 1.0, "body ", b.name, ": restitution = ", b.restitution,
              " must be in [0, 1)");
    FSI_CHECK(std::isfinite(b.minReboundOmega) && b.minReboundOmega > 0.0, "body ", b.name,
              ": the minimum rebound angular velocity = ", b.minReboundOmega, " rad/s must be > 0");
  }
  m0_.assign(bodies_.size(), 0.0);
  m1_.assign(bodies_.size(), 0.0);
}

void HingeSystem::setWindow(double t0, double dt, const std::vector<double>& startMoments,
                            const std::vector<double>& endMoments) {
  FSI_CHECK(std::isfinite(t0) && std::isfinite(dt) && dt > 0.0, "the window [", t0, ", ", t0, " + ", dt,
            "] s must have a finite start and a length > 0");
  FSI_CHECK(startMoments.size() == bodies_.size() && endMoments.size() == bodies_.size(), "expected ",
            bodies_.size(), " moments per window end, got ", startMoments.size(), " and ", endMoments.size());
  t0_ = t0;
  dt_ = dt;
  m0_ = startMoments;
  m1_ = endMoments;
}

double HingeSystem::moment(std::size_t i, double t) const {
  assert(i < bodies_.size());
  const double s = (t - t0_) / dt_;
  return m0_[i] + (m1_[i] - m0_[i]) * s;
}

double HingeSystem::netMoment(std::size_t i, double t, double theta, double omega) const {
  const HingeBody& b = bodies_[i];
  return moment(i, t) - b.spring * (theta - b.restAngle) - b.damping * omega;
}

double HingeSystem::acceleration(std::size_t i, double t, double theta, double omega) const {
  return netMoment(i, t, theta, omega) / bodies_[i].inertia;
}

double HingeSystem::stopAngle(std::size_t i, StopSide side) const {
  assert(side != StopSide::None);
  return side == StopSide::Closed ? bodies_[i].closedAngle : bodies_[i].openAngle;
}

bool HingeSystem::pushedAway(std::size_t i, StopSide side, double t) const {
  return awaySign(side) * netMoment(i, t, stopAngle(i, side), 0.0) > 0.0;
}

double HingeSystem::releaseTime(std::size_t i, StopSide side, double from, double to) const {
  constexpr double never = std::numeric_limits<double>::infinity();
  if (pushedAway(i, side, from)) return from;
  if (!(to > from) || !pushedAway(i, side, to)) return never;
  // The net moment at rest is linear in time: interpolate its root between from and to.
  const double d = awaySign(side);
  const double hf = d * netMoment(i, from, stopAngle(i, side), 0.0);
  const double ht = d * netMoment(i, to, stopAngle(i, side), 0.0);
  assert(hf <= 0.0 && ht > 0.0);
  double tr = from + (to - from) * (-hf / (ht - hf));
  if (!(tr >= from)) tr = from;
  if (!(tr <= to)) tr = to;
  // Round up to the first representable instant at which the moment already points away.
  for (int k = 0; k < 64 && !pushedAway(i, side, tr); ++k) tr = std::nextafter(tr, never);
  if (!pushedAway(i, side, tr) || tr > to) {
    double lo = from, hi = to; // lo: held, hi: pushed away
    while (true) {
      const double mid = lo + 0.5 * (hi - lo);
      if (mid <= lo || mid >= hi) break;
      (pushedAway(i, side, mid) ? hi : lo) = mid;
    }
    tr = hi;
  }
  return tr;
}

BodyState HingeSystem::impact(std::size_t i, StopSide side, double t, double omega) {
  const HingeBody& b = bodies_[i];
  const double d = awaySign(side);
  // An impact velocity can only point into the stop (round-off may leave a grazing velocity).
  const double into = d * omega < 0.0 ? omega : 0.0;
  events_.push_back(StopEvent{t, b.name, side, false, into});
  const double theta = stopAngle(i, side);
  const double rebound = -b.restitution * into;
  if (b.restitution > 0.0 && std::abs(rebound) >= b.minReboundOmega)
    return BodyState{theta, rebound, acceleration(i, t, theta, rebound), StopSide::None};
  if (pushedAway(i, side, t)) return BodyState{theta, 0.0, acceleration(i, t, theta, 0.0), StopSide::None};
  return BodyState{theta, 0.0, 0.0, side};
}

BodyState HingeSystem::release(std::size_t i, StopSide side, double t) {
  events_.push_back(StopEvent{t, bodies_[i].name, side, true, 0.0});
  const double theta = stopAngle(i, side);
  return BodyState{theta, 0.0, acceleration(i, t, theta, 0.0), StopSide::None};
}

BodyState HingeSystem::initialState(std::size_t i, double theta, double omega) const {
  const HingeBody& b = bodies_[i];
  FSI_CHECK(std::isfinite(theta) && theta >= b.closedAngle && theta <= b.openAngle, "body ", b.name,
            ": the initial angle ", theta, " rad lies outside the stops [", b.closedAngle, ", ", b.openAngle, "] rad");
  FSI_CHECK(std::isfinite(omega), "body ", b.name, ": the initial angular velocity must be finite");
  FSI_CHECK(!(theta == b.closedAngle && omega < 0.0) && !(theta == b.openAngle && omega > 0.0), "body ", b.name,
            ": the initial angular velocity ", omega, " rad/s points into the stop the body starts at");
  if (theta == b.closedAngle && omega == 0.0) return BodyState{theta, 0.0, 0.0, StopSide::Closed};
  if (theta == b.openAngle && omega == 0.0) return BodyState{theta, 0.0, 0.0, StopSide::Open};
  return BodyState{theta, omega, 0.0, StopSide::None};
}

std::vector<StopEvent> HingeSystem::takeEvents() { return std::exchange(events_, {}); }

} // namespace fsi::structure
