#pragma once
/// \file EmptyCondition.hpp
/// Front and back planes of a one-cell-thick 2-D slab: no flux, no term.

#include "fluid/fv/patch/PatchCondition.hpp"

#include <limits>

namespace fsi::fluid::fv {

/// Empty patch of a 2-D slab (all empty faces are parallel planes); the out-of-plane velocity
/// component is not solved.
class EmptyCondition final : public PatchCondition {
public:
  double nodesSlideWithin() const override { return std::numeric_limits<double>::infinity(); }
  PatchType type() const override { return PatchType::Empty; }
  Vec3 velocity(const BoundaryFace&, const Vec3& uP, double) const override { return uP; }
  MomentumCoefficients momentum(const BoundaryFace&, const Vec3&, const Vec3&, double, double) const override {
    return {};
  }
  double flux(const BoundaryFace&, const Vec3&, const Vec3&) const override { return 0.0; }
};

} // namespace fsi::fluid::fv
