#pragma once
/// \file PatchCondition.hpp
/// Interface of a boundary condition: what one patch imposes on the velocity, the pressure and
/// the face flux, given as the coefficients the discrete equations take from it (the role of
/// OpenFOAM's fvPatchField). A new kind of boundary (a moving wall, a processor patch) is a new
/// implementation, not a new case in the solver's loops.

#include "fluid/fv/Mesh.hpp"
#include "fluid/fv/patch/PatchSpec.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace fsi::fluid::fv {

/// One boundary face as a condition sees it (geometry at the current time level).
struct BoundaryFace {
  int face = 0;                ///< face index in the mesh
  int cell = 0;                ///< owner cell
  Vec3 centre = Vec3::Zero();  ///< face centre [m]
  Vec3 area = Vec3::Zero();    ///< area vector, out of the domain [m^2]
  Vec3 normal = Vec3::Zero();  ///< unit normal, out of the domain
  double deltaCoeffArea = 0.0; ///< |S|^2 / (d . S) [m]
  double meshFlux = 0.0;       ///< volume the moving face sweeps per unit time [m^3/s] (0 on a static mesh)
  bool wholeDifference = true; ///< wall friction from the whole velocity difference, not its tangential part only
};

/// Momentum coefficients of a boundary face for the owner's row: diag u_P = source (+ the rest).
struct MomentumCoefficients {
  double diag = 0.0;           ///< added to the owner's diagonal [m^3/s]
  Vec3 source = Vec3::Zero();  ///< added to the owner's right-hand side [m^4/s^2]
};

/// Boundary condition of one patch.
class PatchCondition {
public:
  virtual ~PatchCondition() = default;
  /// The configured kind.
  virtual PatchType type() const = 0;
  /// The velocity is imposed (walls, inlets).
  virtual bool fixesVelocity() const { return false; }
  /// The pressure is imposed (pressure inlets and outlets); elsewhere its normal gradient is zero.
  virtual bool fixesPressure() const { return false; }
  /// When the mesh moves, the patch's nodes closer than this to a body [m] may slide in its plane
  /// (0: none, infinity: all; the others stay, or turn with the patch's body).
  virtual double nodesSlideWithin() const { return 0.0; }
  /// With nodesSlideWithin(): the patch is a surface of revolution about this axis (point [m], unit
  /// direction), about which its nodes turn instead of sliding in its planes (none: planes).
  virtual std::optional<std::pair<Vec3, Vec3>> nodesSlideAxis() const { return std::nullopt; }
  /// Imposed pressure at time t [Pa] (fixesPressure() only).
  virtual double pressure(double /*t*/) const { return 0.0; }
  /// Imposed pressure on a face whose velocity is ub, at time t [Pa] (fixesPressure() only).
  virtual double facePressure(const BoundaryFace& /*face*/, const Vec3& /*ub*/, double t) const { return pressure(t); }
  /// Face velocity [m/s] at time t given the owner cell's velocity uP: the imposed velocity, or
  /// the one the condition derives from uP.
  virtual Vec3 velocity(const BoundaryFace& face, const Vec3& uP, double t) const = 0;
  /// Convection by the flux F relative to the mesh [m^3/s] and diffusion with kinematic viscosity
  /// nu [m^2/s] through the face, for the owner's velocity uP and the face velocity ub.
  virtual MomentumCoefficients momentum(const BoundaryFace& face, const Vec3& uP, const Vec3& ub, double F,
                                        double nu) const = 0;
  /// Volume flux through the face [m^3/s] of a velocity field whose face value is ub and whose
  /// cell value extrapolated along the face is uExtrapolated.
  virtual double flux(const BoundaryFace& face, const Vec3& ub, const Vec3& uExtrapolated) const = 0;
  /// Called at the end of a step of dt [s] to the time t [s] with the patch's total outflow
  /// [m^3/s] (a condition with a state of its own advances it; the others ignore it).
  virtual void endStep(double /*outflow*/, double /*t*/, double /*dt*/) {}
  /// The condition's own state (empty for most), saved with the flow for a repeat or a restart.
  virtual std::vector<double> state() const { return {}; }
  /// Sets the state saved by state(); fsi::Error if it is not one of this condition's.
  virtual void setState(const std::vector<double>& /*state*/) {}
};

} // namespace fsi::fluid::fv
