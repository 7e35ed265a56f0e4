#pragma once
/// \file PressureCondition.hpp
/// Pressure inlet or outlet: an imposed static pressure; the velocity extrapolated from the cell
/// where the flow leaves, its normal part only where it enters (as OpenFOAM's
/// pressureInletOutletVelocity).

#include "fluid/fv/patch/PatchCondition.hpp"

namespace fsi::fluid::fv {

/// Imposed pressure (constant, harmonic or from a time table); outflow velocity of zero gradient,
/// inflow velocity normal to the face. A total pressure p0 (spec.totalPressure) gives the face
/// p0 - rho |u|^2 / 2 where the flow enters and p0 where it leaves (as OpenFOAM's totalPressure),
/// with the face velocity of the last update.
class PressureCondition final : public PatchCondition {
public:
  /// The pressure inlet or outlet of `spec`, in a fluid of `density` [kg/m^3].
  PressureCondition(PatchSpec spec, double density) : spec_(std::move(spec)), density_(density) {}
  PatchType type() const override { return spec_.type; }
  bool fixesPressure() const override { return true; }
  double pressure(double t) const override { return spec_.pressureAt(t); }
  double facePressure(const BoundaryFace& face, const Vec3& ub, double t) const override;
  Vec3 velocity(const BoundaryFace& face, const Vec3& uP, double t) const override;
  /// Outflow: convection of the owner's velocity (implicit F u_P); inflow: of its normal part
  /// (explicit, -F (u_P . n) n in the source); no diffusion.
  MomentumCoefficients momentum(const BoundaryFace& face, const Vec3& uP, const Vec3& ub, double F,
                                double nu) const override;
  double flux(const BoundaryFace& face, const Vec3& ub, const Vec3& uExtrapolated) const override;

private:
  PatchSpec spec_;
  double density_;
};

} // namespace fsi::fluid::fv
