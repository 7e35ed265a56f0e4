#pragma once
/// \file WindkesselCondition.hpp
/// Pressure outlet whose pressure comes from a three-element Windkessel (RCR: proximal
/// resistance, compliance, distal resistance), the lumped model of the circulation downstream.

#include "fluid/fv/patch/PressureCondition.hpp"

namespace fsi::fluid::fv {

/// RCR outlet: p = P_c + R_p Q, C dP_c/dt = Q - (P_c - P_d) / R_d, Q the outflow. The velocity,
/// momentum and flux are a pressure outlet's. Over a step to t the pressure takes the outflow Q^n
/// of the step before (explicit in R_p) and P_c^{n+1} from implicit Euler with Q^n, which
/// endStep() then keeps; the state is (P_c, Q, time of the last step).
class WindkesselCondition final : public PatchCondition {
public:
  /// The outlet of `spec` (spec.windkessel set), in a fluid of `density` [kg/m^3].
  WindkesselCondition(const PatchSpec& spec, double density);
  PatchType type() const override { return PatchType::PressureOutlet; }
  bool fixesPressure() const override { return true; }
  double pressure(double t) const override;
  Vec3 velocity(const BoundaryFace& face, const Vec3& uP, double t) const override { return outlet_.velocity(face, uP, t); }
  MomentumCoefficients momentum(const BoundaryFace& face, const Vec3& uP, const Vec3& ub, double F,
                                double nu) const override {
    return outlet_.momentum(face, uP, ub, F, nu);
  }
  double flux(const BoundaryFace& face, const Vec3& ub, const Vec3& uExtrapolated) const override {
    return outlet_.flux(face, ub, uExtrapolated);
  }
  void endStep(double outflow, double t, double dt) override;
  std::vector<double> state() const override { return {capacitor_, outflow_, time_}; }
  void setState(const std::vector<double>& state) override;
  /// Pressure on the compliance, P_c [Pa], at the last step.
  double capacitorPressure() const { return capacitor_; }

private:
  /// P_c after a step dt [s] with the outflow of the last step.
  double capacitorAfter(double dt) const;

  PressureCondition outlet_;
  WindkesselSpec w_;
  double capacitor_;  ///< P_c [Pa]
  double outflow_ = 0.0; ///< Q of the last step [m^3/s]
  double time_;       ///< time of the last step [s] (NaN before the first)
};

} // namespace fsi::fluid::fv
