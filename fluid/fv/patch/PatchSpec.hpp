#pragma once
/// \file PatchSpec.hpp
/// Boundary condition of one patch as configured: its type and the values it imposes.

#include "fluid/fv/Mesh.hpp"

#include "common/TimeTable.hpp"

#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace fsi::fluid::fv {

/// Kind of boundary patch.
enum class PatchType { Wall, VelocityInlet, PressureInlet, PressureOutlet, Symmetry, Empty };

/// Shape of the inlet velocity profile.
enum class InletProfile {
  Uniform,         ///< same speed on every face
  Parabolic,       ///< speed * (1 - r^2/R^2), r = distance from the axis through `centre` along the patch normal
  ParabolicChannel, ///< speed * (1 - s^2/R^2), s = distance from `centre` along `across` (plane channel)
  ParabolicDuct     ///< speed * (1 - s^2/R^2)(1 - q^2/R^2), s along `across`, q along normal x `across` (square duct)
};

/// Three-element Windkessel (RCR) at an outlet: p = P_c + R_p Q, C dP_c/dt = Q - (P_c - P_d) / R_d,
/// Q the volume outflow through the patch.
struct WindkesselSpec {
  double proximalResistance = 0.0; ///< R_p [Pa s/m^3]
  double compliance = 0.0;         ///< C [m^3/Pa]
  double distalResistance = 0.0;   ///< R_d [Pa s/m^3]
  double distalPressure = 0.0;     ///< P_d, the pressure downstream of R_d [Pa]
  double initialPressure = 0.0;    ///< P_c at the start [Pa]
};

/// Configuration of one patch's condition (the values of its `[fluid.patches.<name>]` keys).
struct PatchSpec {
  PatchType type = PatchType::Wall;                 ///< kind
  Vec3 wallVelocity = Vec3::Zero();                 ///< wall velocity (tangential lid motion) [m/s]
  InletProfile profile = InletProfile::Uniform;     ///< velocity-inlet profile
  double speed = 0.0;                               ///< inlet speed: uniform value or profile maximum [m/s]
  std::shared_ptr<const common::TimeTable> speedTable; ///< inlet speed vs time [s -> m/s] (replaces speed)
  std::optional<Vec3> direction;                    ///< inlet flow direction (default: inward normal)
  Vec3 centre = Vec3::Zero();                       ///< profile centre [m]
  double radius = 0.0;                              ///< profile radius or channel half-height [m]
  Vec3 across = Vec3::UnitY();                      ///< across-channel direction (ParabolicChannel, ParabolicDuct)
  double pressure = 0.0;                            ///< static pressure of a pressure patch [Pa]
  std::shared_ptr<const common::TimeTable> pressureTable; ///< pressure vs time [s -> Pa] (replaces pressure)
  double pressureAmplitude = 0.0;                   ///< harmonic part: + amplitude cos(omega t + phase) [Pa]
  double angularFrequency = 0.0;                    ///< omega of the harmonic part [rad/s]
  double phase = 0.0;                               ///< phase of the harmonic part [rad]
  bool totalPressure = false;                       ///< pressure patch: the pressure is the total pressure where the flow enters
  std::optional<WindkesselSpec> windkessel;         ///< pressure outlet: its pressure from a Windkessel (replaces pressure)
  double meshSlideWithin = 0.0;                     ///< wall: on a moving mesh its nodes this close to a body [m] slide along its planar parts
  /// wall with meshSlideWithin: a surface of revolution about the axis (point [m], unit direction)
  /// about which its nodes turn instead of sliding in its planes
  std::optional<std::pair<Vec3, Vec3>> meshSlideAxis;

  /// True when pressure is imposed (pressure inlet/outlet).
  bool fixesPressure() const { return type == PatchType::PressureInlet || type == PatchType::PressureOutlet; }
  /// Patch pressure at time t [Pa].
  double pressureAt(double t) const;
  /// Inlet velocity on a face with centre `x` and outward unit normal `n` at time t [m/s].
  Vec3 inletVelocity(const Vec3& x, const Vec3& n, double t) const;
};

/// Name of a patch type as written in case files ("wall", "velocity_inlet", ...).
std::string patchTypeName(PatchType type);

} // namespace fsi::fluid::fv
