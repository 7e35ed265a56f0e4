#pragma once
/// \file CouplingScheme.hpp
/// Interface of a coupling scheme: runs one time window to acceptance through a SolverLink.

#include "common/transport/Messages.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace fsi::common {
class ByteReader;
class ByteWriter;
class Config;
} // namespace fsi::common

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
  /// Writes what the scheme carries from one accepted window to the next.
  virtual void writeCheckpoint(common::ByteWriter& out) const = 0;
  /// Restores what writeCheckpoint() wrote (fsi::Error when it was written by another scheme).
  virtual void readCheckpoint(common::ByteReader& in) = 0;
};

/// Writes loads (body, moments, force) for a checkpoint.
void writeLoads(common::ByteWriter& out, const std::vector<transport::BodyLoads>& loads);
/// Reads loads written by writeLoads().
std::vector<transport::BodyLoads> readLoads(common::ByteReader& in);
/// Writes body kinematics (for a scheme's checkpoint).
void writeKinematics(common::ByteWriter& out, const std::vector<transport::BodyKinematics>& kinematics);
/// Reads kinematics written by writeKinematics().
std::vector<transport::BodyKinematics> readKinematics(common::ByteReader& in);

/// Settings of `[coupling]`.
struct CouplingSettings;

/// Reads `[coupling]` and builds the scheme it names ("weak" or "strong"); `link` is borrowed.
std::unique_ptr<CouplingScheme> makeCouplingScheme(const common::Config& config, SolverLink& link);

} // namespace fsi::coupler
