#pragma once
/// \file HingeSystem.hpp
/// The equations of motion of rigid bodies rotating about fixed hinge axes between two stops,
/// the external moment of the current coupling window, and the stop law (impact, hold, release).

#include "structure/StructureModel.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace fsi::structure {

/// Parameters of one rigid body rotating about a fixed hinge axis between a closed and an open stop.
struct HingeBody {
  std::string name;              ///< body name
  double inertia = 0.0;          ///< moment of inertia about the hinge axis [kg m^2]
  double closedAngle = 0.0;      ///< angle of the closed stop [rad]
  double openAngle = 0.0;        ///< angle of the open stop [rad], > closedAngle
  double spring = 0.0;           ///< torsional spring stiffness [N m/rad], >= 0
  double restAngle = 0.0;        ///< angle at which the spring exerts no moment [rad]
  double damping = 0.0;          ///< viscous damping coefficient [N m s/rad], >= 0
  double restitution = 0.0;      ///< coefficient of restitution of an impact on a stop [-], in [0, 1)
  double minReboundOmega = 1e-2; ///< rebounds slower than this are made inelastic [rad/s], > 0
};

/// The ODE of N independent hinged bodies, I θ'' = M(t) − k (θ − θ_rest) − c ω, with θ limited
/// between two stops, and the stop law shared by every integrator:
/// - a body reaching a stop with angular velocity ω rebounds with −e ω when e > 0 and |e ω| is at
///   least minReboundOmega; otherwise the impact is inelastic (ω → 0);
/// - after an inelastic impact the body is held at the stop (ω = α = 0) as long as the net moment
///   with the body at rest there, M(t) − k (θ_stop − θ_rest), does not point away from the stop;
/// - a held body is released at the instant that net moment points away from the stop.
/// The external moment M(t) of each body is linear over the current window (see setWindow()).
/// Impacts and releases are recorded as StopEvents until takeEvents().
class HingeSystem {
public:
  /// Checks the parameters (fsi::Error naming the body on an invalid value) and keeps them.
  explicit HingeSystem(std::vector<HingeBody> bodies);

  /// Number of bodies.
  std::size_t size() const { return bodies_.size(); }
  /// Parameters of body i.
  const HingeBody& body(std::size_t i) const { return bodies_[i]; }
  /// Parameters of every body.
  const std::vector<HingeBody>& bodies() const { return bodies_; }

  /// Sets the external moments of the window [t0, t0 + dt]: linear in time from startMoments at t0
  /// to endMoments at t0 + dt [N m], one value per body.
  void setWindow(double t0, double dt, const std::vector<double>& startMoments, const std::vector<double>& endMoments);
  /// Start of the current window [s].
  double windowStart() const { return t0_; }
  /// Length of the current window [s].
  double windowLength() const { return dt_; }

  /// External moment on body i at time t of the current window [N m].
  double moment(std::size_t i, double t) const;
  /// Net moment on body i at time t in state (theta [rad], omega [rad/s]): external − spring − damper [N m].
  double netMoment(std::size_t i, double t, double theta, double omega) const;
  /// Angular acceleration of free body i at time t in state (theta, omega) [rad/s^2].
  double acceleration(std::size_t i, double t, double theta, double omega) const;
  /// Angle of the given stop of body i [rad] (side must not be None).
  double stopAngle(std::size_t i, StopSide side) const;

  /// True when the net moment on body i, at rest at stop `side` at time t, points away from it.
  bool pushedAway(std::size_t i, StopSide side, double t) const;
  /// Earliest instant in [from, to] [s] at which body i, held at `side`, is pushed away from it
  /// (the root of a linear function, rounded up to the first instant where pushedAway() holds);
  /// +infinity when it stays held until `to`.
  double releaseTime(std::size_t i, StopSide side, double from, double to) const;

  /// Applies the stop law to body i reaching stop `side` at time t [s] with angular velocity
  /// omega [rad/s] (towards the stop), records the impact, and returns the state just after it.
  BodyState impact(std::size_t i, StopSide side, double t, double omega);
  /// Releases body i held at `side` at time t [s], records the release, and returns its free state.
  BodyState release(std::size_t i, StopSide side, double t);
  /// State of body i starting at angle theta [rad] with angular velocity omega [rad/s]: held when
  /// it is at a stop and not moving away from it. Throws fsi::Error when theta lies outside the
  /// stops or omega points into the stop it touches.
  BodyState initialState(std::size_t i, double theta, double omega) const;

  /// Stop events recorded since the last call, in the order recorded.
  std::vector<StopEvent> takeEvents();

private:
  std::vector<HingeBody> bodies_;
  double t0_ = 0.0;
  double dt_ = 1.0;
  std::vector<double> m0_;
  std::vector<double> m1_;
  std::vector<StopEvent> events_;
};

} // namespace fsi::structure
