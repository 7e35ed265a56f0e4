#pragma once
/// \file StrongCouplingScheme.hpp
/// Tight coupling: sub-iterations in each window until the kinematics and moments converge.

#include "coupler/Acceleration.hpp"
#include "coupler/ConvergenceMeasure.hpp"
#include "coupler/CouplingScheme.hpp"
#include "coupler/CouplingSettings.hpp"
#include "coupler/SolverLink.hpp"

#include <memory>

namespace fsi::coupler {

/// Serial scheme, structure first. Iteration 0: structure under the predicted moments, fluid
/// under the resulting kinematics. Iteration k >= 1: structure under the fluid's latest moments
/// gives x̃; converged when x̃ and the moments stop changing; otherwise the acceleration turns
/// (x, x̃) into the next kinematics x for the fluid. The fixed-point variable x stacks θ, ω and α
/// of every body (3 rows per body), so the quasi-Newton least squares never works on one row.
/// Kinematics the fluid cannot take (a motion its mesh cannot follow) are replaced by a relaxed
/// step from the last ones it took toward the structure's answer to them (in the first
/// iteration: from the window's start state toward the structure's prediction), the fraction
/// halved on each further rejection, up to maxRetreats tries.
class StrongCouplingScheme final : public CouplingScheme {
public:
  /// `link` is borrowed.
  StrongCouplingScheme(SolverLink& link, const CouplingSettings& settings);
  WindowResult runWindow(std::uint32_t window, double t, double dt) override;
  /// Writes the loads of the last two windows (the predictor's input), the last accepted
  /// kinematics and the acceleration's reused information (IQN-ILS: the columns of the last
  /// `reuse` windows).
  void writeCheckpoint(common::ByteWriter& out) const override;
  /// Restores them.
  void readCheckpoint(common::ByteReader& in) override;

  /// Tries after a rejected iterate before the run stops.
  static constexpr int maxRetreats = 12;
  static_assert(maxRetreats <= static_cast<int>(transport::maxIterationSkip), "the solvers would refuse the numbers");

private:
  std::vector<transport::BodyLoads> predictLoads() const;
  /// The fluid's answer `loads` to x was a rejection: sets x to anchor + s (target − anchor), s
  /// the relaxation (at most ½; half of it if x was that step already) halved on each further
  /// rejection, until the fluid takes it (each try a new iteration of `step`); returns the loads;
  /// counts the tries in `retreats`. `fromAcceleration`: x was the acceleration's, whose
  /// information is then dropped.
  transport::Loads retreat(Step& step, std::vector<transport::BodyKinematics>& x,
                           const std::vector<transport::BodyKinematics>& anchor,
                           const std::vector<transport::BodyKinematics>& target, transport::Loads loads,
                           int& retreats, bool fromAcceleration);

  SolverLink& link_;
  CouplingSettings settings_;
  std::unique_ptr<Acceleration> acceleration_;
  ResidualConvergenceMeasure theta_, omega_, moment_;
  std::vector<transport::BodyLoads> accepted_, acceptedBefore_; // loads of the last two windows
  std::vector<transport::BodyKinematics> lastKinematics_;         // of the last accepted window
};

} // namespace fsi::coupler
