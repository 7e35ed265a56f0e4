#pragma once
/// \file TimeLeft.hpp
/// The launcher's estimate of a run's wall time left.

namespace fsi::launcher {

/// Estimate of the wall time left: the simulated time's rate since the first row seen.
class TimeLeft {
public:
  /// Wall seconds left at simulated time t [s] and wall time `wall` [s] (negative: not known yet).
  double at(double t, double wall, double end) {
    if (t0_ < 0) {
      t0_ = t;
      wall0_ = wall;
    }
    return t > t0_ ? (end - t) * (wall - wall0_) / (t - t0_) : -1.0;
  }

private:
  double t0_ = -1.0, wall0_ = 0.0;
};

} // namespace fsi::launcher
