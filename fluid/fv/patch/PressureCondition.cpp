#include "fluid/fv/patch/PressureCondition.hpp"

namespace fsi::fluid::fv {

namespace {
/// Velocity that enters through the face: the owner's, without its tangential part.
Vec3 inflowVelocity(const BoundaryFace& face, const Vec3& uP) { return uP.dot(face.normal) * face.normal; }
} // namespace

Vec3 PressureCondition::velocity(const BoundaryFace& face, const Vec3& uP, double) const {
  return uP.dot(face.normal) < 0.0 ? inflowVelocity(face, uP) : uP;
}

MomentumCoefficients PressureCondition::momentum(const BoundaryFace& face, const Vec3& uP, const Vec3&, double F,
                                                 double) const {
  // Outflow carries the owner's velocity out (implicit); inflow brings in the normal part of the
  // owner's velocity, explicitly (uP extrapolated in time): an implicit F u_P with F < 0 would
  // lower the owner's diagonal.
  if (F >= 0.0) return {F, Vec3::Zero()};
  return {0.0, -F * inflowVelocity(face, uP)};
}

double PressureCondition::facePressure(const BoundaryFace& face, const Vec3& ub, double t) const {
  const double p = spec_.pressureAt(t);
  return spec_.totalPressure && ub.dot(face.normal) < 0.0 ? p - 0.5 * density_ * ub.squaredNorm() : p;
}

double PressureCondition::flux(const BoundaryFace& face, const Vec3&, const Vec3& uExtrapolated) const {
  return uExtrapolated.dot(face.area);
}

} // namespace fsi::fluid::fv
