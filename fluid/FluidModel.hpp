#pragma once
/// \file FluidModel.hpp
/// Interface of a fluid model as seen by fsi-fluid: given body kinematics at the end of a
/// window, solve the window and return the loads on every body.

#include "common/RepeatableModel.hpp"
#include "common/transport/Messages.hpp"

#include <filesystem>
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

namespace fsi::fluid {

/// Loads and global figures at the end of a window.
struct FluidResult {
  std::vector<transport::BodyLoads> loads; ///< one entry per body, in the order of the kinematics given
  double flowRate = 0.0;                   ///< volume flow rate through the valve [m^3/s]
  double pressureDrop = 0.0;               ///< transvalvular pressure difference [Pa]
  /// Why the model could not take the kinematics ("" when it solved the window); the loads of
  /// a rejected window are zero, and the model's state is the saved one's after a restore.
  std::string rejected;
};

/// The answer to kinematics a model cannot take: the reason, and zero loads for every body.
inline FluidResult refusedResult(const std::vector<transport::BodyKinematics>& bodies, std::string reason) {
  FluidResult r;
  r.rejected = std::move(reason);
  for (const auto& k : bodies) r.loads.push_back(transport::BodyLoads{k.body, 0.0, 0.0, {0.0, 0.0, 0.0}});
  return r;
}

/// The coupling message carrying `result`.
inline transport::Loads loadsMessage(const FluidResult& result) {
  transport::Loads l;
  l.bodies = result.loads;
  l.flowRate = result.flowRate;
  l.pressureDrop = result.pressureDrop;
  l.rejected = result.rejected;
  return l;
}

/// A fluid model that can repeat a window from a saved state.
class FluidModel : public common::RepeatableModel {
public:  /// Solves [t, t + dt] with the bodies moving to `bodies` at t + dt; returns the loads at t + dt.
  virtual FluidResult advance(double t, double dt, const std::vector<transport::BodyKinematics>& bodies) = 0;
  /// Accepts the window ending at `t` (e.g. writes field output).
  virtual void accept(double t) {}
  /// Ends the run (flushes outputs).
  virtual void finish() {}
  /// The angle range [rad] of each body by name (the structure's stops): a model that makes its
  /// geometry anew at the bodies' angles makes it at the nearest angle within them (the
  /// kinematics of a coupling iterate may overshoot a stop slightly).
  virtual void setAngleLimits(const std::map<std::string, std::pair<double, double>>& /*limits*/) {}
  /// Bodies the model computes loads for, in order; empty when it serves any body it is given.
  virtual std::vector<std::string> bodyNames() const { return {}; }
  /// Writes the state the next window starts from (after the last accepted window) for a
  /// checkpoint: fields and the time levels of the time scheme, the mesh state, output counters.
  /// Restoring it in a model built from the same case continues bit for bit.
  virtual void writeCheckpoint(common::ByteWriter& out) const = 0;
  /// Restores a state written by writeCheckpoint(); fsi::Error when it does not fit this model.
  virtual void readCheckpoint(common::ByteReader& in) = 0;
};

/// Builds the model named by `[fluid] model`; reads and checks every `[fluid]` key.
/// `outputDir` is where the model may write its own files (empty: none).
std::unique_ptr<FluidModel> makeFluidModel(const common::Config& config, const std::filesystem::path& outputDir);

/// Checks every `[fluid]` key as makeFluidModel does, without building the finite-volume model
/// or meshing its geometry (see checkFvCase); returns the bodies the model computes loads for
/// (empty: any body it is given).
std::vector<std::string> checkFluidCase(const common::Config& config);

/// `[fluid]` keys of how the models solve, not of what they solve (a resumed run may change them).
std::vector<std::string> numericsKeys();

} // namespace fsi::fluid
