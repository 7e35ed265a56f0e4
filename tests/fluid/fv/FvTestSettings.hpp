#pragma once
/// \file FvTestSettings.hpp
/// Solver settings shared by the fv tests.

#include "fluid/fv/FvSettings.hpp"

#include <numbers>

namespace fsi::fluid::fv::test {

/// Plane channel of height h between the walls "bottom" (y = 0) and "top" (y = h) of a box mesh:
/// parabolic inflow of peak `umax` [m/s] on "left", pressure outlet "right", symmetry planes
/// "back"/"front"; density 1, viscosity `mu`.
inline FvSettings channelSettings(double h, double mu, double umax) {
  FvSettings s;
  s.density = 1.0;
  s.viscosity = mu;
  PatchSpec inlet;
  inlet.type = PatchType::VelocityInlet;
  inlet.profile = InletProfile::ParabolicChannel;
  inlet.speed = umax;
  inlet.radius = h / 2;
  inlet.centre = Vec3(0, h / 2, 0);
  PatchSpec outlet;
  outlet.type = PatchType::PressureOutlet;
  PatchSpec symmetry;
  symmetry.type = PatchType::Symmetry;
  s.patches = {{"left", inlet}, {"right", outlet}, {"bottom", {}}, {"top", {}}, {"back", symmetry}, {"front", symmetry}};
  return s;
}

/// Lid-driven cavity on a box mesh (one cell deep, "back"/"front" empty): walls "left", "right",
/// "bottom", the lid "top" moving at 1 m/s along x; density 1, viscosity `mu`.
inline FvSettings cavitySettings(double mu) {
  FvSettings s;
  s.density = 1.0;
  s.viscosity = mu;
  PatchSpec wall;
  PatchSpec lid;
  lid.wallVelocity = Vec3(1, 0, 0);
  PatchSpec empty;
  empty.type = PatchType::Empty;
  s.patches = {{"left", wall}, {"right", wall}, {"bottom", wall}, {"top", lid}, {"back", empty}, {"front", empty}};
  return s;
}

/// A box mesh whose sides are all symmetry planes (slip walls), `left` and `right` its ends, in a
/// fluid of `density` [kg/m^3] and dynamic `viscosity` [Pa s].
inline FvSettings slipChannelSettings(const PatchSpec& left, const PatchSpec& right, double density, double viscosity) {
  FvSettings s;
  s.density = density;
  s.viscosity = viscosity;
  PatchSpec slip;
  slip.type = PatchType::Symmetry;
  s.patches = {{"left", left}, {"right", right}, {"bottom", slip}, {"top", slip}, {"back", slip}, {"front", slip}};
  return s;
}

/// The hinged-plate slab of plate.geo: inflow of `speed` [m/s] on "inlet", pressure outlet,
/// walls, empty front and back; the body "plate" on its patch, hinged on the z axis, positive
/// angles turning it from +y toward +x, at 30 deg in the mesh; the mesh follows by smoothing.
inline FvSettings plateSlabSettings(double speed) {
  FvSettings s;
  s.density = 1060.0;
  s.viscosity = 3.7e-3;
  PatchSpec inlet;
  inlet.type = PatchType::VelocityInlet;
  inlet.speed = speed;
  PatchSpec outlet;
  outlet.type = PatchType::PressureOutlet;
  PatchSpec empty;
  empty.type = PatchType::Empty;
  s.patches = {{"inlet", inlet}, {"outlet", outlet}, {"walls", {}}, {"plate", {}}, {"front", empty}, {"back", empty}};
  BodySpec plate;
  plate.name = "plate";
  plate.patch = "plate";
  plate.axis.direction = Vec3(0, 0, -1);
  plate.meshAngle = 30.0 * std::numbers::pi / 180.0;
  s.bodies = {plate};
  s.motion.method = "smoothing";
  return s;
}

} // namespace fsi::fluid::fv::test
