#include "fluid/fv/Gradient.hpp"

#include "common/Error.hpp"

#include <Eigen/LU>

namespace fsi::fluid::fv {

Gradient::Gradient(const Mesh& mesh, GradientScheme scheme) : mesh_(&mesh), scheme_(scheme) { update(); }

void Gradient::update() {
  if (scheme_ != GradientScheme::LeastSquares) return;
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  std::vector<Eigen::Matrix3d> a(n, Eigen::Matrix3d::Zero());
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  const auto& d = m.delta();
  for (int f = 0; f < m.nFaces(); ++f) {
    const Vec3& df = d[f];
    const Eigen::Matrix3d dd = df * df.transpose() / df.squaredNorm();
    a[own[f]] += dd;
    if (f < m.nInternalFaces()) a[nei[f]] += dd;
  }
  inverse_.resize(n);
  for (int c = 0; c < n; ++c) {
    Eigen::FullPivLU<Eigen::Matrix3d> lu(a[c]);
    FSI_CHECK(lu.isInvertible(), "least-squares gradient: cell ", c, " has a degenerate stencil");
    inverse_[c] = lu.inverse();
  }
}

GradField Gradient::operator()(const Eigen::Ref<const Eigen::VectorXd>& cell, const Eigen::Ref<const Eigen::VectorXd>& boundary) const {
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  const int nif = m.nInternalFaces();
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  GradField g = GradField::Zero(n, 3);
  if (scheme_ == GradientScheme::LeastSquares) {
    const auto& d = m.delta();
#pragma omp parallel for schedule(static)
    for (int c = 0; c < n; ++c) {
      Vec3 b = Vec3::Zero();
      for (int f : m.cellFaces()[c]) {
        const Vec3& df = d[f];
        const double w = 1.0 / df.squaredNorm();
        if (f < nif) {
          const int other = own[f] == c ? nei[f] : own[f];
          const double sign = own[f] == c ? 1.0 : -1.0;
          b += (sign * w) * df * (cell[other] - cell[c]);
        } else {
          b += w * df * (boundary[f - nif] - cell[c]);
        }
      }
      g.row(c) = (inverse_[c] * b).transpose();
    }
  } else {
    const auto& S = m.faceAreas();
    const auto& w = m.weights();
    for (int f = 0; f < nif; ++f) {
      const double pf = w[f] * cell[own[f]] + (1.0 - w[f]) * cell[nei[f]];
      g.row(own[f]) += pf * S[f].transpose();
      g.row(nei[f]) -= pf * S[f].transpose();
    }
    for (int f = nif; f < m.nFaces(); ++f) g.row(own[f]) += boundary[f - nif] * S[f].transpose();
    for (int c = 0; c < n; ++c) g.row(c) /= m.cellVolumes()[c];
  }
  return g;
}

} // namespace fsi::fluid::fv
