#include "fluid/fv/patch/SymmetryCondition.hpp"

namespace fsi::fluid::fv {

Vec3 SymmetryCondition::velocity(const BoundaryFace& face, const Vec3& uP, double) const {
  return uP - uP.dot(face.normal) * face.normal;
}

MomentumCoefficients SymmetryCondition::momentum(const BoundaryFace& face, const Vec3& uP, const Vec3&, double,
                                                 double nu) const {
  // diffusion through the plane acts on the normal part only: g (u_P - u_t) with the tangential
  // part u_t of the owner's velocity extrapolated in time, not of the last face velocity (that
  // lag acted as a drag g (u^{n+1} - u^n) on the tangential flow, first order in dt)
  const double g = nu * face.deltaCoeffArea;
  return {g, g * velocity(face, uP, 0.0)};
}

double SymmetryCondition::flux(const BoundaryFace& face, const Vec3&, const Vec3&) const { return face.meshFlux; }

} // namespace fsi::fluid::fv
