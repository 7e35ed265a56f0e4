#pragma once
/// \file CouplingScheme.hpp
/// Interface of a coupling scheme: runs one time window to acceptance through a SolverLink.

#include "common/transport/Messages.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace fsi::common {
class Config;
}

namespace fsi::coupler {

class SolverLink;

/// What a window ended with.
struct WindowResult {
  std::vector<transport::BodyKinematics> kinematics; ///< accepted structure state at t + dt
  transport::Loads loads;                            ///< fluid loads the accepted state used
  int iterations = 0;                                ///< fluid solves in the window
  double residual = 0.0;                             ///< final relative residual (no unit)
  bool converged = true;                             ///< false when max_iterations was reached
};

/// Drives the two solvers through one window.
class CouplingScheme {
public:
  virtual ~CouplingScheme() = default;
  /// Runs window `window` = [t, t + dt] until it is accepted (the caller then accepts it in the solvers).
  virtual WindowResult runWindow(std::uint32_t window, double t, double dt) = 0;
};

/// Settings of `[coupling]`.
struct CouplingSettings;

/// Reads `[coupling]` and builds the scheme it names ("weak" or "strong"); `link` is borrowed.
std::unique_ptr<CouplingScheme> makeCouplingScheme(const common::Config& config, SolverLink& link);

} // namespace fsi::coupler
