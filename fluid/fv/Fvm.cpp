#include "fluid/fv/Fvm.hpp"

#include <algorithm>
#include <cassert>

namespace fsi::fluid::fv {

TimeCoefficients TimeCoefficients::euler(double dt) { return {1.0 / dt, -1.0 / dt, 0.0, dt}; }

TimeCoefficients TimeCoefficients::bdf2(double dt, double dtOld) {
  const double r = dt / dtOld;
  return {(1.0 + 2.0 * r) / ((1.0 + r) * dt), -(1.0 + r) / dt, r * r / ((1.0 + r) * dt), dt};
}

namespace fvm {

FvMatrix ddt(const Mesh& mesh, const TimeCoefficients& tc, const VectorField& uOld, const VectorField& uOldOld,
             const std::vector<double>& volOld, const std::vector<double>& volOldOld) {
  FvMatrix m(mesh, 3);
  const auto& vol = mesh.cellVolumes();
  const int n = mesh.nCells();
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n; ++c) {
    m.diag[c] = tc.c0 * vol[c];
    for (int k = 0; k < 3; ++k)
      m.source(c, k) = -(tc.c1 * volOld[c] * uOld(c, k) + tc.c2 * volOldOld[c] * uOldOld(c, k));
  }
  return m;
}

void addDiv(const Mesh& mesh, const Eigen::VectorXd& flux, FvMatrix& m) {
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  for (int f = 0; f < mesh.nInternalFaces(); ++f) {
    const double F = flux[f];
    m.diag[own[f]] += std::max(F, 0.0);
    m.upper[f] += std::min(F, 0.0);
    m.diag[nei[f]] += std::max(-F, 0.0);
    m.lower[f] -= std::max(F, 0.0);
  }
}

void addLaplacian(const Mesh& mesh, double gamma, FvMatrix& m) {
  const auto& own = mesh.owner();
  const auto& nei = mesh.neighbour();
  const auto& dca = mesh.deltaCoeffArea();
  for (int f = 0; f < mesh.nInternalFaces(); ++f) {
    const double g = gamma * dca[f];
    m.diag[own[f]] += g;
    m.diag[nei[f]] += g;
    m.upper[f] -= g;
    m.lower[f] -= g;
  }
}

FvMatrix div(const Mesh& mesh, const Eigen::VectorXd& flux, int components) {
  FvMatrix m(mesh, components);
  addDiv(mesh, flux, m);
  return m;
}

FvMatrix laplacian(const Mesh& mesh, double gamma, int components) {
  FvMatrix m(mesh, components);
  addLaplacian(mesh, gamma, m);
  return m;
}

} // namespace fvm
} // namespace fsi::fluid::fv
