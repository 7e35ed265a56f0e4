#include "fluid/fv/Loads.hpp"

#include <cassert>

namespace fsi::fluid::fv {

PatchLoads computePatchLoads(const Mesh& mesh, int patch, const Eigen::VectorXd& pBoundary, const VectorField& u,
                             const VectorField& uBoundary, double mu, const Vec3& point, const Vec3& axis) {
  assert(patch >= 0 && patch < static_cast<int>(mesh.patches().size()));
  const Patch& pa = mesh.patches()[patch];
  const int nif = mesh.nInternalFaces();
  const auto& S = mesh.faceAreas();
  const auto& cf = mesh.faceCentres();
  const auto& dca = mesh.deltaCoeffArea();
  const auto& own = mesh.owner();
  PatchLoads l;
  for (int f = pa.start; f < pa.end(); ++f) {
    const int b = f - nif;
    const Vec3 fp = pBoundary[b] * S[f];
    const Vec3 fv = mu * dca[f] * (u.row(own[f]) - uBoundary.row(b)).transpose();
    const Vec3 r = cf[f] - point;
    l.forcePressure += fp;
    l.forceViscous += fv;
    l.momentPressure += r.cross(fp);
    l.momentViscous += r.cross(fv);
  }
  const Vec3 e = axis.normalized();
  l.axisMomentPressure = l.momentPressure.dot(e);
  l.axisMomentViscous = l.momentViscous.dot(e);
  return l;
}

} // namespace fsi::fluid::fv
