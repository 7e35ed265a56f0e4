#pragma once
/// \file NewmarkIntegrator.hpp
/// Newmark-beta integration of hinged bodies, with stop contacts located inside the step.

#include "structure/TimeIntegrator.hpp"

#include <cstddef>

namespace fsi::structure {

/// The Newmark method
///   θ1 = θ0 + h ω0 + h² [(1/2 − β) α0 + β α1],   ω1 = ω0 + h [(1 − γ) α0 + γ α1],
/// with α1 from the equation of motion at the end of the step. The spring and damper are linear,
/// so the implicit update of each body is in closed form:
///   α1 = (M(t + h) − k (θ* − θ_rest) − c ω*) / (I + β h² k + γ h c),
/// θ*, ω* being the predictors above without α1. β = 1/4, γ = 1/2 (average acceleration) is
/// second order and conserves the energy of a free spring exactly. When the end of a step lies
/// beyond a stop, the fraction of the step at which the Newmark sub-step of that length lands on
/// the stop is found by bisection to round-off (under a constant moment it is the root of the
/// Newmark displacement quadratic), the stop law is applied there and the rest of the step follows.
/// A held body is released at the analytic instant the moment reverses (HingeSystem::releaseTime()).
class NewmarkIntegrator final : public TimeIntegrator {
public:
  /// Creates the integrator; requires 1/2 <= gamma <= 1 and gamma/2 <= beta <= 1
  /// (unconditionally stable), otherwise throws fsi::Error.
  explicit NewmarkIntegrator(double beta = 0.25, double gamma = 0.5);

  /// Newmark β [-].
  double beta() const { return beta_; }
  /// Newmark γ [-].
  double gamma() const { return gamma_; }

  /// Borrows the system (see TimeIntegrator::init()).
  void init(HingeSystem& system) override;
  /// One Newmark step per body from t to t + dt [s], through its stop events (see TimeIntegrator::step()).
  void step(std::vector<BodyState>& x, double& t, double dt) override;
  /// "newmark(beta=…, gamma=…)".
  std::string name() const override;

private:
  struct SubStep {
    double dtheta; // θ1 − θ0 [rad]
    double omega;  // ω1 [rad/s]
    double alpha;  // α1 [rad/s^2]
  };
  /// Newmark step of length tau from (tA, s with acceleration alphaA) to tB = tA + tau.
  SubStep subStep(std::size_t i, const BodyState& s, double alphaA, double tau, double tB) const;
  /// Advances body i from tBegin to tEnd through its stop events.
  BodyState advanceBody(std::size_t i, BodyState s, double tBegin, double tEnd);

  double beta_;
  double gamma_;
  HingeSystem* system_ = nullptr;
};

} // namespace fsi::structure
