#include "fluid/fv/patch/SymmetryCondition.hpp"

namespace fsi::fluid::fv {

Vec3 SymmetryCondition::velocity(const BoundaryFace& face, const Vec3& uP, double) const {
  return uP - uP.dot(face.normal) * face.normal;
}

MomentumCoefficients SymmetryCondition::momentum(const BoundaryFace& face, const Vec3& uP, const Vec3&, double,
                                                 double nu) const {
  // diffusion through the plane acts on the normal part only: g (u_P - u_t), u_t the tangential
  // part of the owner's velocity extrapolated in time (second order for the flow along the plane)
  const double g = nu * face.deltaCoeffArea;
  return {g, g * velocity(face, uP, 0.0)};
}

double SymmetryCondition::flux(const BoundaryFace& face, const Vec3&, const Vec3&) const { return face.meshFlux; }

} // namespace fsi::fluid::fv
