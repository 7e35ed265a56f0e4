#pragma once
/// \file StructureModel.hpp
/// Interface of a valve structure: rigid bodies rotating about hinge axes between stops.

#include "common/RepeatableModel.hpp"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fsi::common {
class ByteReader;
class ByteWriter;
class Config;
}

namespace fsi::structure {

/// Which stop a body rests against.
enum class StopSide { None, Closed, Open };

/// Kinematic state of one hinged body.
struct BodyState {
  double theta = 0.0;            ///< angle between body and orifice plane [rad]
  double omega = 0.0;            ///< angular velocity [rad/s], positive opening
  double alpha = 0.0;            ///< angular acceleration [rad/s^2]
  StopSide stop = StopSide::None;///< stop the body rests against, if any
};

/// A body reaching or leaving a stop.
struct StopEvent {
  double time = 0.0;             ///< instant of the event [s]
  std::string body;              ///< body name
  StopSide stop = StopSide::None;///< stop concerned
  bool release = false;          ///< false: impact on the stop, true: leaves it
  double impactVelocity = 0.0;   ///< angular velocity just before impact [rad/s] (0 for a release)
};

/// A valve structure made of hinged rigid bodies. The external moment on each body varies
/// linearly over a window, from the value accepted at the end of the previous window to the
/// value given to advance(); in the first window it is constant.
class StructureModel : public common::RepeatableModel {
public:
  /// Names of the bodies, in the order used by every vector argument and result.
  virtual const std::vector<std::string>& bodyNames() const = 0;
  /// Moment of inertia of each body about its hinge axis [kg m^2].
  virtual std::vector<double> inertias() const = 0;
  /// Current state of every body.
  virtual std::vector<BodyState> state() const = 0;
  /// Closed and open stop of every body [rad].
  virtual std::vector<std::pair<double, double>> stops() const = 0;
  // saveState() / restoreState() (RepeatableModel): restoring also discards the events recorded since.
  /// Advances from t to t + dt under the external moments (one per body, at t + dt) [N m].
  virtual void advance(double t, double dt, const std::vector<double>& moments) = 0;
  /// Accepts the window: its end state and end moments become the start of the next window.
  virtual void accept() = 0;
  /// Stop events of the accepted windows not yet taken, oldest first.
  virtual std::vector<StopEvent> takeEvents() = 0;
  /// Writes the state the next window starts from (after the last accepted window) for a
  /// checkpoint; restoring it in a model built from the same case continues bit for bit.
  virtual void writeCheckpoint(common::ByteWriter& out) const = 0;
  /// Restores a state written by writeCheckpoint(); fsi::Error when it does not fit this model.
  virtual void readCheckpoint(common::ByteReader& in) = 0;
};

/// Closed and open stop [rad] of every body of `model`, by body name.
std::map<std::string, std::pair<double, double>> stopsByBody(const StructureModel& model);

/// Names of the bodies of the valve `[structure] model` names, in order, without building it.
std::vector<std::string> bodyNamesOf(const common::Config& config);

/// Builds the model named by `[structure] model` with its integrator `[structure] integrator`.
/// Reads and checks every `[structure]` key; throws fsi::Error listing what is accepted.
std::unique_ptr<StructureModel> makeStructureModel(const common::Config& config);

/// Lower-case name of a stop side ("none", "closed", "open").
const char* stopName(StopSide side);

} // namespace fsi::structure
