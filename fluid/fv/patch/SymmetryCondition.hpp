#pragma once
/// \file SymmetryCondition.hpp
/// Symmetry plane: zero normal velocity and flux, zero normal gradient of the rest.

#include "fluid/fv/patch/PatchCondition.hpp"

#include <limits>

namespace fsi::fluid::fv {

/// Symmetry plane; its face velocity is the tangential part of the owner's velocity.
class SymmetryCondition final : public PatchCondition {
public:
  double nodesSlideWithin() const override { return std::numeric_limits<double>::infinity(); }
  PatchType type() const override { return PatchType::Symmetry; }
  Vec3 velocity(const BoundaryFace& face, const Vec3& uP, double t) const override;
  MomentumCoefficients momentum(const BoundaryFace& face, const Vec3& uP, const Vec3& ub, double F,
                                double nu) const override;
  /// The mesh flux (zero for faces sliding in the plane).
  double flux(const BoundaryFace& face, const Vec3& ub, const Vec3& uExtrapolated) const override;
};

} // namespace fsi::fluid::fv
