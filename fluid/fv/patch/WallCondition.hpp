#pragma once
/// \file WallCondition.hpp
/// No-slip wall: the fluid takes the wall's velocity and nothing crosses the wall.

#include "fluid/fv/patch/PatchCondition.hpp"

namespace fsi::fluid::fv {

/// A wall at rest or sliding in its own plane with a fixed velocity (a lid). The face flux is the
/// face's mesh flux: no flow through the wall, moving or not.
class WallCondition : public PatchCondition {
public:
  /// A wall whose surface moves with `velocity` [m/s] (tangential; zero for a wall at rest); its
  /// mesh nodes closer than `slideWithin` [m] to a body slide along its planar parts, or turn about
  /// `slideAxis` (point, unit direction) when it is a surface of revolution; the others stay.
  explicit WallCondition(const Vec3& velocity = Vec3::Zero(), double slideWithin = 0.0,
                         std::optional<std::pair<Vec3, Vec3>> slideAxis = std::nullopt)
      : velocity_(velocity), slideWithin_(slideWithin), slideAxis_(std::move(slideAxis)) {}
  PatchType type() const final { return PatchType::Wall; }
  bool fixesVelocity() const final { return true; }
  double nodesSlideWithin() const final { return slideWithin_; }
  std::optional<std::pair<Vec3, Vec3>> nodesSlideAxis() const final { return slideAxis_; }
  Vec3 velocity(const BoundaryFace& face, const Vec3& uP, double t) const override;
  /// Friction mu |S|/d_n (u_b - u_P), implicit in u_P; where the face is not flagged
  /// wholeDifference the normal part is taken back explicitly (at a no-slip wall d(u.n)/dn = 0 by
  /// continuity, and the two-point difference of u.n is a first-order error the wall cell's
  /// pressure would balance).
  MomentumCoefficients momentum(const BoundaryFace& face, const Vec3& uP, const Vec3& ub, double F,
                                double nu) const final;
  double flux(const BoundaryFace& face, const Vec3& ub, const Vec3& uExtrapolated) const final;

private:
  Vec3 velocity_;
  double slideWithin_;
  std::optional<std::pair<Vec3, Vec3>> slideAxis_;
};

} // namespace fsi::fluid::fv
