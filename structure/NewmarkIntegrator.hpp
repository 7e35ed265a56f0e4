#pragma once
/// \file NewmarkIntegrator.hpp
/// Newmark-beta and generalized-alpha integration of hinged bodies, with stop contacts located
/// inside the step.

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
///
/// The generalized-alpha method (Chung & Hulbert 1993) takes the same updates with the equation of
/// motion at intermediate instants,
///   I [(1 − αm) α1 + αm α0] = M(t + (1 − αf) h) − k (θ_{1−αf} − θ_rest) − c ω_{1−αf},
/// x_{1−αf} = (1 − αf) x1 + αf x0, and α0 the acceleration carried from the step before (the
/// method's own variable, not the equation of motion at t). From the spectral radius at infinite
/// frequency ρ∞ ∈ [0, 1]: αm = (2ρ∞ − 1)/(ρ∞ + 1), αf = ρ∞/(ρ∞ + 1), γ = 1/2 − αm + αf,
/// β = (1 − αm + αf)²/4. It is second order for every ρ∞; ρ∞ = 1 is the average acceleration
/// method, smaller ρ∞ damp the motion that a step cannot resolve. Where the fluid's added inertia
/// dwarfs the body's, the angle is set by the fluid and Newmark's velocity and acceleration keep a
/// mode that flips sign every step (amplification −1 for β = 1/4, γ = 1/2); generalized-alpha damps
/// it by ρ∞ per step.
class NewmarkIntegrator final : public TimeIntegrator {
public:
  /// Creates the Newmark method; requires 1/2 <= gamma <= 1 and gamma/2 <= beta <= 1
  /// (unconditionally stable), otherwise throws fsi::Error.
  explicit NewmarkIntegrator(double beta = 0.25, double gamma = 0.5);

  /// The generalized-alpha method of spectral radius rhoInfinity in [0, 1] at infinite frequency
  /// (otherwise throws fsi::Error).
  static NewmarkIntegrator generalizedAlpha(double rhoInfinity);

  /// Newmark β [-].
  double beta() const { return beta_; }
  /// Newmark γ [-].
  double gamma() const { return gamma_; }
  /// Weight αm of the start acceleration in the equation of motion [-] (0: Newmark).
  double alphaM() const { return alphaM_; }
  /// Weight αf of the start state and moment in the equation of motion [-] (0: Newmark).
  double alphaF() const { return alphaF_; }

  /// Borrows the system (see TimeIntegrator::init()).
  void init(HingeSystem& system) override;
  /// One Newmark step per body from t to t + dt [s], through its stop events (see TimeIntegrator::step()).
  void step(std::vector<BodyState>& x, double& t, double dt) override;
  /// "newmark(beta=…, gamma=…)" or "generalized_alpha(rho_infinity=…)".
  std::string name() const override;

private:
  NewmarkIntegrator(double beta, double gamma, double alphaM, double alphaF, double rhoInfinity);

  struct SubStep {
    double dtheta; // θ1 − θ0 [rad]
    double omega;  // ω1 [rad/s]
    double alpha;  // α1 [rad/s^2]
  };
  /// Step of length tau from (s with acceleration alphaA) to tB; the moment is taken at tB − αf tau.
  SubStep subStep(std::size_t i, const BodyState& s, double alphaA, double tau, double tB) const;
  /// True for the generalized-alpha method (αm or αf not zero): the start acceleration is carried.
  bool carriesAcceleration() const { return alphaM_ != 0.0 || alphaF_ != 0.0; }
  /// Advances body i from tBegin to tEnd through its stop events.
  BodyState advanceBody(std::size_t i, BodyState s, double tBegin, double tEnd);

  double beta_;
  double gamma_;
  double alphaM_ = 0.0;
  double alphaF_ = 0.0;
  double rhoInfinity_ = 1.0; // of the generalized-alpha method
  HingeSystem* system_ = nullptr;
};

} // namespace fsi::structure
