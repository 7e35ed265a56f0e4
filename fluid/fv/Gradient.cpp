#include "fluid/fv/Gradient.hpp"

#include "common/Error.hpp"
#include "fluid/fv/FaceSums.hpp"
#include "fluid/fv/Parallel.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cassert>

namespace fsi::fluid::fv {

Gradient::Gradient(const Mesh& mesh, GradientScheme scheme, std::vector<std::vector<BoundaryStencil>> variants)
    : mesh_(&mesh), scheme_(scheme), variants_(std::move(variants)) {
  for (const auto& v : variants_)
    FSI_CHECK(static_cast<int>(v.size()) == mesh.nBoundaryFaces(), "gradient: boundary stencil list of the wrong size");
  build();
}

namespace {
std::array<double, 6> packSymmetric(const Eigen::Matrix3d& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 1), m(1, 2), m(2, 2)};
}
/// y = M x for a symmetric M packed by packSymmetric.
inline Vec3 symmetricTimes(const double* m, const Vec3& x) {
  return {m[0] * x[0] + m[1] * x[1] + m[2] * x[2], m[1] * x[0] + m[3] * x[1] + m[4] * x[2],
          m[2] * x[0] + m[4] * x[1] + m[5] * x[2]};
}
} // namespace

template <class Kind> bool Gradient::cellFit(int c, const Kind& kind, Eigen::Matrix3d& inverse, unsigned& mask) const {
  // kind(f) for a boundary face f; internal faces are always values
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero(), aSkipped = Eigen::Matrix3d::Zero();
  bool anySkipped = false;
  unsigned zng = 0, skipped = 0;
  int k = 0;
  for (int f : m.cellFaces()[c]) {
    const BoundaryStencil kf = f < nif ? BoundaryStencil::Value : kind(f);
    if (kf == BoundaryStencil::ZeroNormalGradient) {
      const Vec3 nf = m.faceAreas()[f].normalized();
      a += nf * nf.transpose();
      zng |= 1u << k;
    } else {
      const Vec3 df = m.delta(f);
      const Eigen::Matrix3d dd = df * df.transpose() / df.squaredNorm();
      if (kf == BoundaryStencil::Skip) {
        aSkipped += dd;
        anySkipped = true;
        skipped |= 1u << k;
      } else {
        a += dd;
      }
    }
    ++k;
  }
  // skipped faces stay in where the others leave the fit (near-)singular
  bool useSkipped = false;
  if (anySkipped) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a, Eigen::EigenvaluesOnly);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> esAll(a + aSkipped, Eigen::EigenvaluesOnly);
    useSkipped = es.eigenvalues()[0] < 0.05 * esAll.eigenvalues()[2];
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(useSkipped ? Eigen::Matrix3d(a + aSkipped) : a);
  if (!lu.isInvertible()) return false;
  inverse = lu.inverse();
  mask = zng | (useSkipped ? 0u : skipped);
  return true;
}

template <class Kind> bool Gradient::maskedFit(int c, const Kind& kind, unsigned mask, Eigen::Matrix3d& inverse) const {
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  int k = 0;
  for (int f : m.cellFaces()[c]) {
    if (f >= nif && kind(f) == BoundaryStencil::ZeroNormalGradient) {
      const Vec3 nf = m.faceAreas()[f].normalized();
      a += nf * nf.transpose();
    } else if (!(mask & (1u << k))) {
      const Vec3 df = m.delta(f);
      a += df * df.transpose() / df.squaredNorm();
    }
    ++k;
  }
  // the normal matrix is symmetric positive semi-definite: an explicit inverse, singular when the
  // determinant is negligible against the scale of the matrix
  bool invertible = false;
  double det = 0.0;
  const double scale = a.diagonal().maxCoeff();
  a.computeInverseAndDetWithCheck(inverse, det, invertible, 1e-12 * scale * scale * scale);
  return invertible;
}

void Gradient::build() {
  if (scheme_ != GradientScheme::LeastSquares) return;
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  const int nif = m.nInternalFaces();
  const IndexLists& cf = m.cellFaces();
  const std::vector<int>& start = cf.offsets();
  other_.resize(cf.totalSize());
  inverse_.resize(static_cast<std::size_t>(n));
  alt_.assign(variants_.size(), Variant{});
  int maxFaces = 0;
  for (int c = 0; c < n; ++c) maxFaces = std::max(maxFaces, static_cast<int>(cf[c].size()));
  FSI_CHECK(maxFaces <= 8, "least-squares gradient: a cell has more than 8 faces");
  for (std::size_t v = 0; v < variants_.size(); ++v) {
    Variant& var = alt_[v];
    var.altIndex.assign(static_cast<std::size_t>(n), -1);
    int nAlt = 0;
    for (int c = 0; c < n; ++c) {
      bool any = false;
      for (int f : cf[c]) any = any || (f >= nif && variants_[v][f - nif] != BoundaryStencil::Value);
      if (any) var.altIndex[c] = nAlt++;
    }
    var.altInverse.resize(static_cast<std::size_t>(nAlt));
    var.altMask.resize(static_cast<std::size_t>(nAlt));
  }
  const auto plain = [](int) { return BoundaryStencil::Value; };
  int degenerate = -1;
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n; ++c) {
    int k = start[c];
    for (int f : cf[c]) other_[k++] = f < nif ? (own[f] == c ? nei[f] : own[f]) : -1 - (f - nif);
    Eigen::Matrix3d inv;
    unsigned mask = 0;
    bool ok = cellFit(c, plain, inv, mask);
    if (ok) inverse_[c] = packSymmetric(inv);
    for (std::size_t v = 0; v < variants_.size() && ok; ++v) {
      const int at = alt_[v].altIndex[c];
      if (at < 0) continue;
      const auto& kinds = variants_[v];
      ok = cellFit(c, [&](int f) { return kinds[f - nif]; }, inv, mask);
      alt_[v].altInverse[at] = packSymmetric(inv);
      alt_[v].altMask[at] = static_cast<unsigned char>(mask);
    }
    if (!ok) {
#pragma omp critical(fsi_fv_gradient)
      degenerate = std::max(degenerate, c);
    }
  }
  FSI_CHECK(degenerate < 0, "least-squares gradient: cell ", degenerate, " has a degenerate stencil");
}

void Gradient::update() {
  if (scheme_ != GradientScheme::LeastSquares) return;
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  const int nif = m.nInternalFaces();
  const auto plain = [](int) { return BoundaryStencil::Value; };
  int degenerate = -1;
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n; ++c) {
    Eigen::Matrix3d inv;
    bool ok = maskedFit(c, plain, 0u, inv);
    if (ok) inverse_[c] = packSymmetric(inv);
    for (std::size_t v = 0; v < variants_.size() && ok; ++v) {
      const int at = alt_[v].altIndex[c];
      if (at < 0) continue;
      const auto& kinds = variants_[v];
      ok = maskedFit(c, [&](int f) { return kinds[f - nif]; }, alt_[v].altMask[at], inv);
      alt_[v].altInverse[at] = packSymmetric(inv);
    }
    if (!ok) {
#pragma omp critical(fsi_fv_gradient)
      degenerate = std::max(degenerate, c);
    }
  }
  FSI_CHECK(degenerate < 0, "least-squares gradient: cell ", degenerate, " has a degenerate stencil after the mesh moved");
}

std::size_t Gradient::memoryBytes() const {
  std::size_t b = other_.capacity() * sizeof(int) + inverse_.capacity() * sizeof(inverse_[0]);
  for (const auto& v : alt_)
    b += v.altIndex.capacity() * sizeof(int) + v.altInverse.capacity() * sizeof(v.altInverse[0]) + v.altMask.capacity();
  for (const auto& v : variants_) b += v.capacity();
  return b;
}

void Gradient::fitOf(int c, int variant, const double*& inverse, unsigned& mask) const {
  if (variant > 0) {
    const Variant& v = alt_[static_cast<std::size_t>(variant - 1)];
    const int at = v.altIndex[c];
    if (at >= 0) {
      inverse = v.altInverse[at].data();
      mask = v.altMask[at];
      return;
    }
  }
  inverse = inverse_[c].data();
  mask = 0;
}

template <class Visit> const double* Gradient::visitStencil(int c, int variant, Visit&& visit) const {
  const Mesh& m = *mesh_;
  const int* st = m.cellFaces().offsets().data();
  const Vec3* xc = m.cellCentres().data();
  const Vec3* xf = m.faceCentres().data() + m.nInternalFaces();
  const double* inv;
  unsigned mask;
  fitOf(c, variant, inv, mask);
  const Vec3 x0 = xc[c];
  for (int k = 0; k < st[c + 1] - st[c]; ++k) {
    if (mask & (1u << k)) continue;
    const int o = other_[st[c] + k];
    const Vec3 d = (o >= 0 ? xc[o] : xf[-1 - o]) - x0;
    visit(o, d, d.squaredNorm());
  }
  return inv;
}

GradField Gradient::operator()(const Eigen::Ref<const Eigen::VectorXd>& cell, const Eigen::Ref<const Eigen::VectorXd>& boundary,
                               int variant) const {
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  assert(variant >= 0 && variant <= static_cast<int>(variants_.size()));
  if (scheme_ == GradientScheme::LeastSquares) {
    GradField g(n, 3);
#pragma omp parallel for schedule(static)
    for (int c = 0; c < n; ++c) {
      const double vc = cell[c];
      Vec3 sum = Vec3::Zero();
      const double* inv = visitStencil(c, variant, [&](int o, const Vec3& d, double d2) {
        sum += (((o >= 0 ? cell[o] : boundary[-1 - o]) - vc) / d2) * d;
      });
      g.row(c) = symmetricTimes(inv, sum).transpose();
    }
    return g;
  }
  return gauss(cell, boundary, nullptr);
}

GradField Gradient::correctedGauss(const Eigen::Ref<const Eigen::VectorXd>& cell,
                                   const Eigen::Ref<const Eigen::VectorXd>& boundary, const GradField* plain) const {
  if (plain) return gauss(cell, boundary, plain);
  const GradField own = gauss(cell, boundary, nullptr);
  return gauss(cell, boundary, &own);
}

GradField Gradient::gauss(const Eigen::Ref<const Eigen::VectorXd>& cell, const Eigen::Ref<const Eigen::VectorXd>& boundary,
                          const GradField* correction) const {
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  const int nif = m.nInternalFaces();
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  const auto& S = m.faceAreas();
  const auto& w = m.weights();
  const auto& vol = m.cellVolumes();
  std::vector<double> pf(static_cast<std::size_t>(m.nFaces())); // face values
#pragma omp parallel for schedule(static) if (nif > parallelLoopSize)
  for (int f = 0; f < nif; ++f) {
    const int a = own[f], b = nei[f];
    pf[f] = w[f] * cell[a] + (1.0 - w[f]) * cell[b];
    if (correction) {
      const Vec3 skew = m.skewVector(f);
      pf[f] += (w[f] * correction->row(a) + (1.0 - w[f]) * correction->row(b)).dot(skew.transpose());
    }
  }
  for (int f = nif; f < m.nFaces(); ++f) pf[f] = boundary[f - nif];
  GradField g(n, 3);
  sumOverCellFaces<Vec3>(
      m, [&](int f) { return Vec3(pf[f] * S[f]); }, [&](int c, const Vec3& sum) { g.row(c) = sum.transpose() / vol[c]; });
  return g;
}

std::array<GradField, 3> Gradient::vector(const VectorField& cell, const VectorField& boundary, int variant) const {
  if (scheme_ != GradientScheme::LeastSquares)
    return {(*this)(cell.col(0), boundary.col(0)), (*this)(cell.col(1), boundary.col(1)),
            (*this)(cell.col(2), boundary.col(2))};
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  std::array<GradField, 3> g{GradField(n, 3), GradField(n, 3), GradField(n, 3)};
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n; ++c) {
    const Vec3 vc = cell.row(c).transpose();
    Eigen::Matrix3d acc = Eigen::Matrix3d::Zero(); // acc(k, i) = sum dv_k d_i / |d|^2
    const double* inv = visitStencil(c, variant, [&](int o, const Vec3& d, double d2) {
      const Vec3 dv = (o >= 0 ? Vec3(cell.row(o).transpose()) : Vec3(boundary.row(-1 - o).transpose())) - vc;
      acc.noalias() += dv * (d / d2).transpose();
    });
    for (int k = 0; k < 3; ++k) g[k].row(c) = symmetricTimes(inv, acc.row(k).transpose()).transpose();
  }
  return g;
}

} // namespace fsi::fluid::fv
