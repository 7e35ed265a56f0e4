#pragma once
/// \file SolverLink.hpp
/// The coupler's view of the two solvers: solve the structure or the fluid for one iteration
/// of one window, accept a window, stop the run.

#include "common/transport/Messages.hpp"

#include <cstdint>
#include <utility>

namespace fsi::coupler {

/// Which window and iteration a request belongs to, and what the solver is to do.
struct Step {
  std::uint32_t window = 0;                              ///< window index
  std::uint32_t iteration = 0;                           ///< iteration inside the window
  double t = 0.0;                                        ///< window start [s]
  double dt = 0.0;                                       ///< window length [s]
  transport::Action action = transport::Action::Advance; ///< Advance on the first solve of a window, else Repeat
};

/// Access to the two solvers, remote (DDS) or in-process.
class SolverLink {
public:
  virtual ~SolverLink() = default;
  /// Structure solve under `loads` (empty: no moment); returns the kinematics at t + dt.
  virtual transport::Kinematics solveStructure(const Step& step, const std::vector<transport::BodyLoads>& loads) = 0;
  /// Fluid solve with the bodies at `kinematics` at t + dt; returns the loads at t + dt.
  virtual transport::Loads solveFluid(const Step& step, const std::vector<transport::BodyKinematics>& kinematics) = 0;
  /// Structure solve under `loads`, then fluid solve with the structure's kinematics unchanged.
  /// A link may overlap the two (the fluid reading the structure's answer directly).
  virtual std::pair<transport::Kinematics, transport::Loads> solveStructureThenFluid(
      const Step& step, const std::vector<transport::BodyLoads>& loads) {
    auto k = solveStructure(step, loads);
    auto l = solveFluid(step, k.bodies);
    return {std::move(k), std::move(l)};
  }
  /// Both solvers accept the window of `step`.
  virtual void accept(const Step& step) = 0;
  /// Both solvers end the run.
  virtual void stop(const Step& step) = 0;
};

} // namespace fsi::coupler
