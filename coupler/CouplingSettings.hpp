#pragma once
/// \file CouplingSettings.hpp
/// The `[coupling]` settings of a case (see the README for each key).

#include "coupler/Acceleration.hpp"

#include <string>

namespace fsi::common {
class Config;
}

namespace fsi::coupler {

/// Under-relaxation factor of weak coupling as a function of time.
struct WeakRelaxation {
  std::string rule = "constant"; ///< "constant" or "ramp"
  double w = 0.01;               ///< factor at the start (the study's 0.01)
  double wMax = 0.1;             ///< ramp: factor at the end of the ramp
  double rampStart = 0.0;        ///< ramp: time the ramp begins [s]
  double rampTime = 0.01;        ///< ramp: duration of the linear ramp [s]
  /// Factor used for the window that starts at t [s].
  double at(double t) const;
};

/// Everything `[coupling]` sets.
struct CouplingSettings {
  std::string scheme = "weak";            ///< "weak" or "strong"
  WeakRelaxation relaxation;              ///< weak coupling
  AccelerationSettings acceleration;      ///< strong coupling
  int maxIterations = 50;                 ///< strong: iterations per window at most
  bool failOnMaxIterations = true;        ///< strong: true stops the run, false warns and goes on
  double absTheta = 1e-9;                 ///< strong: absolute limit on the angle change [rad]
  double absOmega = 1e-6;                 ///< strong: absolute limit on the velocity change [rad/s]
  double absMoment = 1e-12;               ///< strong: absolute limit on the moment change [N m]
  double relTolerance = 1e-6;             ///< strong: relative limit on every change (no unit)
  int extrapolation = 1;                  ///< strong: order of the first-iterate load predictor (0 or 1)
  double alphaLimit = 1e8;                ///< |alpha| above this means the coupling diverged [rad/s^2]
};

/// Reads and checks `[coupling]` (every key is read whatever the scheme, so switching
/// `scheme` alone is always valid).
CouplingSettings readCouplingSettings(const common::Config& config);

} // namespace fsi::coupler
