#include "fluid/fv/Fvc.hpp"

#include <algorithm>

namespace fsi::fluid::fv::fvc {

Eigen::VectorXd div(const Mesh& mesh, const Eigen::VectorXd& faceFlux) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(mesh.nCells());
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const int nif = mesh.nInternalFaces();
  for (int f = 0; f < nif; ++f) {
    d[own[f]] += faceFlux[f];
    d[nei[f]] -= faceFlux[f];
  }
  for (int f = nif; f < mesh.nFaces(); ++f) d[own[f]] += faceFlux[f];
  return d;
}

Eigen::VectorXd convectionCorrection(const Mesh& mesh, const Eigen::VectorXd& flux,
                                     const Eigen::Ref<const Eigen::VectorXd>& u, const GradField& gradU,
                                     ConvectionScheme scheme) {
  Eigen::VectorXd src = Eigen::VectorXd::Zero(mesh.nCells());
  if (scheme == ConvectionScheme::Upwind) return src;
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const auto& cf = mesh.faceCentres();
  const auto& cc = mesh.cellCentres();
  const bool limited = scheme == ConvectionScheme::LimitedLinearUpwind;
  for (int f = 0; f < mesh.nInternalFaces(); ++f) {
    const double F = flux[f];
    const int c = F >= 0.0 ? own[f] : nei[f];
    const int d = F >= 0.0 ? nei[f] : own[f];
    double corr = gradU.row(c).dot((cf[f] - cc[c]).transpose());
    if (limited) corr = std::clamp(corr, std::min(u[c], u[d]) - u[c], std::max(u[c], u[d]) - u[c]);
    src[own[f]] -= F * corr;
    src[nei[f]] += F * corr;
  }
  return src;
}

Eigen::VectorXd laplacianCorrection(const Mesh& mesh, double gamma, const GradField& gradU, const NonOrthLimit& limit) {
  return gamma * nonOrthFlux(mesh, gradU, nullptr, limit);
}

Eigen::VectorXd nonOrthFlux(const Mesh& mesh, const GradField& cellGrad, Eigen::VectorXd* faceFlux,
                            const NonOrthLimit& limit) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(mesh.nCells());
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const auto& w = mesh.weights();
  if (faceFlux) faceFlux->setZero(mesh.nFaces());
  for (int f = 0; f < mesh.nInternalFaces(); ++f) {
    const int a = own[f], b = nei[f];
    const Vec3 g = (w[f] * cellGrad.row(a) + (1.0 - w[f]) * cellGrad.row(b)).transpose();
    double q = mesh.nonOrthCorrection(f).dot(g);
    if (limit.values) {
      const double bound = limit.ratio * mesh.deltaCoeffArea()[f] * std::abs((*limit.values)[b] - (*limit.values)[a]);
      q = std::clamp(q, -bound, bound);
    }
    s[a] += q;
    s[b] -= q;
    if (faceFlux) (*faceFlux)[f] = q;
  }
  return s;
}

} // namespace fsi::fluid::fv::fvc
