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

GradField interpolate(const Mesh& mesh, const GradField& g) {
  const int nf = mesh.nFaces();
  const int nif = mesh.nInternalFaces();
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const auto& w = mesh.weights();
  GradField out(nf, 3);
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nf; ++f) {
    if (f < nif)
      out.row(f) = w[f] * g.row(own[f]) + (1.0 - w[f]) * g.row(nei[f]);
    else
      out.row(f) = g.row(own[f]);
  }
  return out;
}

Eigen::MatrixXd convectionCorrection(const Mesh& mesh, const Eigen::VectorXd& flux, const VectorField& u,
                                     const std::array<GradField, 3>& gradU, ConvectionScheme scheme) {
  Eigen::MatrixXd src = Eigen::MatrixXd::Zero(mesh.nCells(), 3);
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
    const Vec3 r = cf[f] - cc[c];
    for (int k = 0; k < 3; ++k) {
      double corr = gradU[k].row(c).dot(r);
      if (limited) {
        const double lo = std::min(u(c, k), u(d, k)) - u(c, k);
        const double hi = std::max(u(c, k), u(d, k)) - u(c, k);
        corr = std::clamp(corr, lo, hi);
      }
      const double fluxCorr = F * corr;
      src(own[f], k) -= fluxCorr;
      src(nei[f], k) += fluxCorr;
    }
  }
  return src;
}

Eigen::MatrixXd laplacianCorrection(const Mesh& mesh, double gamma, const std::array<GradField, 3>& gradU) {
  Eigen::MatrixXd src = Eigen::MatrixXd::Zero(mesh.nCells(), 3);
  for (int k = 0; k < 3; ++k) {
    const GradField gf = interpolate(mesh, gradU[k]);
    Eigen::VectorXd s = nonOrthFlux(mesh, gf);
    src.col(k) = gamma * s;
  }
  return src;
}

Eigen::VectorXd nonOrthFlux(const Mesh& mesh, const GradField& faceGrad, Eigen::VectorXd* faceFlux) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(mesh.nCells());
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const auto& k = mesh.nonOrthCorrection();
  if (faceFlux) faceFlux->setZero(mesh.nFaces());
  for (int f = 0; f < mesh.nInternalFaces(); ++f) {
    const double q = k[f].dot(faceGrad.row(f).transpose());
    s[own[f]] += q;
    s[nei[f]] -= q;
    if (faceFlux) (*faceFlux)[f] = q;
  }
  return s;
}

} // namespace fsi::fluid::fv::fvc
