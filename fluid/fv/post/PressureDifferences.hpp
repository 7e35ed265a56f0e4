#pragma once
/// \file PressureDifferences.hpp
/// Pressure differences across the bodies near points of their surfaces (such as the mid-points
/// of a leaflet's leading and trailing edges), following the bodies as they turn.

#include "fluid/fv/FvSettings.hpp"

#include <vector>

namespace fsi::fluid::fv {

class FvSolver;

/// Evaluates `[fluid.bodies.<b>.pressure_difference.<name>]`: the area-weighted mean wall
/// pressure of the body's faces on the outer side (face normal within 60 deg of the outer normal)
/// minus that on the inner side, over the faces whose centre lies within `radius` of the point
/// measured along the surface (the offset along the normal, across the body, does not count).
/// The point and the normal turn with the body from the angle they are given at to its present
/// angle, whatever mesh it is on.
class PressureDifferences {
public:
  /// Checks every spec against the solver's mesh at its present angles: the body exists and
  /// faces of its patch lie on both sides; throws fsi::Error naming the section otherwise.
  PressureDifferences(std::vector<PressureDifferenceSpec> specs, const FvSolver& solver);
  /// p_outer - p_inner [Pa] of every spec, in order (NaN where a side has no face).
  std::vector<double> sample(const FvSolver& solver) const;
  /// The specs.
  const std::vector<PressureDifferenceSpec>& specs() const { return specs_; }

private:
  /// Mean pressures on the outer and inner side, and the number of faces on each.
  struct Sides {
    double outer = 0.0, inner = 0.0;
    int nOuter = 0, nInner = 0;
  };
  Sides evaluate(const PressureDifferenceSpec& spec, const FvSolver& solver) const;

  std::vector<PressureDifferenceSpec> specs_;
};

} // namespace fsi::fluid::fv
