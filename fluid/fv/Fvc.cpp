#include "fluid/fv/Fvc.hpp"

#include "fluid/fv/FaceSums.hpp"
#include "fluid/fv/Parallel.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace fsi::fluid::fv::fvc {

Eigen::VectorXd div(const Mesh& mesh, const Eigen::VectorXd& faceFlux) {
  Eigen::VectorXd d(mesh.nCells());
  sumOverCellFaces<double>(
      mesh, [&](int f) { return faceFlux[f]; }, [&](int c, double sum) { d[c] = sum; });
  return d;
}

Eigen::VectorXd convectionCorrection(const Mesh& mesh, const Eigen::VectorXd& flux,
                                     const Eigen::Ref<const Eigen::VectorXd>& u, const GradField& gradU,
                                     ConvectionScheme scheme, const Eigen::VectorXd* faceWeights) {
  if (scheme == ConvectionScheme::Upwind) return Eigen::VectorXd::Zero(mesh.nCells());
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const auto& cf = mesh.faceCentres();
  const auto& cc = mesh.cellCentres();
  const bool limited = scheme == ConvectionScheme::LimitedLinearUpwind;
  const int nif = mesh.nInternalFaces();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(mesh.nFaces()); // minus the face's correction flux
#pragma omp parallel for schedule(static) if (nif > parallelLoopSize)
  for (int f = 0; f < nif; ++f) {
    const double F = flux[f];
    const int c = F >= 0.0 ? own[f] : nei[f];
    const int d = F >= 0.0 ? nei[f] : own[f];
    double corr = gradU.row(c).dot((cf[f] - cc[c]).transpose());
    if (limited) corr = std::clamp(corr, std::min(u[c], u[d]) - u[c], std::max(u[c], u[d]) - u[c]);
    q[f] = -(F * corr) * (faceWeights ? (*faceWeights)[f] : 1.0);
  }
  return div(mesh, q);
}

Eigen::VectorXd courantNumbers(const Mesh& mesh, const Eigen::VectorXd& flux, double dt) {
  const IndexLists& cellFaces = mesh.cellFaces(); // each cell's faces in face order
  const int n = mesh.nCells();
  Eigen::VectorXd courant(n);
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
  for (int c = 0; c < n; ++c) {
    double sumAbs = 0.0;
    for (int f : cellFaces[c]) sumAbs += std::abs(flux[f]);
    courant[c] = 0.5 * sumAbs * dt / mesh.cellVolumes()[c];
  }
  return courant;
}

Eigen::VectorXd courantBlendWeights(const Mesh& mesh, const Eigen::VectorXd& courant, double from, double to) {
  assert(0.0 <= from && from < to);
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const int nif = mesh.nInternalFaces();
  Eigen::VectorXd w(mesh.nFaces());
#pragma omp parallel for schedule(static) if (nif > parallelLoopSize)
  for (int f = 0; f < nif; ++f) {
    const double co = std::max(courant[own[f]], courant[nei[f]]);
    w[f] = std::clamp((to - co) / (to - from), 0.0, 1.0);
  }
  for (int f = nif; f < mesh.nFaces(); ++f) w[f] = std::clamp((to - courant[own[f]]) / (to - from), 0.0, 1.0);
  return w;
}

Eigen::VectorXd laplacianCorrection(const Mesh& mesh, double gamma, const GradField& gradU, const NonOrthLimit& limit) {
  return gamma * nonOrthFlux(mesh, gradU, nullptr, limit);
}

Eigen::VectorXd nonOrthFlux(const Mesh& mesh, const GradField& cellGrad, Eigen::VectorXd* faceFlux,
                            const NonOrthLimit& limit) {
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const auto& w = mesh.weights();
  const int nif = mesh.nInternalFaces();
  Eigen::VectorXd local;
  Eigen::VectorXd& q = faceFlux ? *faceFlux : local;
  q.setZero(mesh.nFaces());
#pragma omp parallel for schedule(static) if (nif > parallelLoopSize)
  for (int f = 0; f < nif; ++f) {
    const int a = own[f], b = nei[f];
    const Vec3 g = (w[f] * cellGrad.row(a) + (1.0 - w[f]) * cellGrad.row(b)).transpose();
    double qf = mesh.nonOrthCorrection(f).dot(g);
    if (limit.values) {
      const double bound = limit.ratio * mesh.deltaCoeffArea()[f] * std::abs((*limit.values)[b] - (*limit.values)[a]);
      qf = std::clamp(qf, -bound, bound);
    }
    q[f] = qf;
  }
  return div(mesh, q);
}

} // namespace fsi::fluid::fv::fvc
