// Womersley pulsatile flow in a tetrahedral pipe driven by p_in(t) = A cos(w t), p_out = 0,
// against u(r,t) = Re{ A/(i w rho L) [1 - J0(beta r/R)/J0(beta)] e^{i w t} }, beta = i^{3/2} alpha.
#include "FvTestMeshes.hpp"

#include "common/TimeTable.hpp"
#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/GmshReader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

using namespace fsi::fluid::fv;
using cplx = std::complex<double>;

namespace {

/// Bessel J0 of a complex argument by its power series (std::cyl_bessel_j is real only).
cplx besselJ0(cplx z) {
  const cplx q = -0.25 * z * z;
  cplx term = 1.0, sum = 1.0;
  for (int k = 1; k < 200; ++k) {
    term *= q / double(k * k);
    sum += term;
    if (std::abs(term) < 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

constexpr double R = 0.5, L = 1.0, nu = 0.01, alpha = 3.0, A = 0.04;

double womersley(double r, double t) {
  const double w = alpha * alpha * nu / (R * R);
  const cplx beta = alpha * std::exp(cplx(0, 3.0 * M_PI / 4.0));
  const cplx u = A / (cplx(0, w) * L) * (1.0 - besselJ0(beta * r / R) / besselJ0(beta)) * std::exp(cplx(0, w * t));
  return u.real();
}

} // namespace

TEST(FvWomersley, BesselSeries) {
  // real argument against the standard library, and J0(i x) = I0(x)
  for (double x : {0.0, 0.5, 2.0, 4.5}) {
    EXPECT_NEAR(besselJ0(x).real(), std::cyl_bessel_j(0.0, x), 1e-13);
    EXPECT_NEAR(besselJ0(cplx(0, x)).real(), std::cyl_bessel_i(0.0, x), 1e-12 * std::cyl_bessel_i(0.0, x));
  }
}

namespace {
/// Runs one period from the exact state; returns the largest relative L2 error at quarter periods.
double runWomersley(double h) {
  const double w = alpha * alpha * nu / (R * R);
  const double period = 2 * M_PI / w;
  const auto dir = test::scratchDir("womersley");
  auto mesh = std::make_unique<Mesh>(readGmshMesh(test::makePipeMesh(dir / "pipe.msh", R, L, h)));
  FvSettings s;
  s.density = 1.0;
  s.viscosity = nu;
  std::vector<double> tt, pp;
  for (int i = 0; i <= 4000; ++i) {
    tt.push_back(2.0 * period * i / 4000);
    pp.push_back(A * std::cos(w * tt.back()));
  }
  PatchCondition inlet;
  inlet.type = PatchType::PressureInlet;
  inlet.pressureTable = std::make_shared<fsi::common::TimeTable>(tt, pp);
  PatchCondition outlet;
  outlet.type = PatchType::PressureOutlet;
  s.patches = {{"inlet", inlet}, {"outlet", outlet}, {"wall", {}}};
  FvSolver solver(std::move(mesh), s);
  const Mesh& m = solver.mesh();
  VectorField u0 = VectorField::Zero(m.nCells(), 3);
  Eigen::VectorXd p0(m.nCells());
  for (int c = 0; c < m.nCells(); ++c) {
    const Vec3& x = m.cellCentres()[c];
    u0(c, 0) = womersley(std::hypot(x.y(), x.z()), 0.0);
    p0[c] = A * (1.0 - x.x() / L);
  }
  solver.setVelocity(u0);
  solver.setPressure(p0);
  const int stepsPerPeriod = 80;
  const double dt = period / stepsPerPeriod;
  double maxRel = 0.0, umaxExact = 0.0;
  for (int c = 0; c < m.nCells(); ++c)
    for (int k = 0; k < 8; ++k) umaxExact = std::max(umaxExact, std::abs(womersley(std::hypot(m.cellCentres()[c].y(), m.cellCentres()[c].z()), k * period / 8)));
  for (int i = 1; i <= stepsPerPeriod; ++i) {
    EXPECT_TRUE(solver.step(dt).converged);
    if (i % (stepsPerPeriod / 4) != 0) continue;
    double e2 = 0, vol = 0;
    for (int c = 0; c < m.nCells(); ++c) {
      const Vec3& x = m.cellCentres()[c];
      const double ex = womersley(std::hypot(x.y(), x.z()), solver.time());
      e2 += m.cellVolumes()[c] * std::pow(solver.velocity()(c, 0) - ex, 2);
      vol += m.cellVolumes()[c];
    }
    const double rel = std::sqrt(e2 / vol) / umaxExact;
    maxRel = std::max(maxRel, rel);
    std::printf("Womersley alpha = %.1f, %d tets, t/T = %.2f: L2 error / max|u| = %.3e\n", alpha, m.nCells(),
                solver.time() / period, rel);
  }
  return maxRel;
}
} // namespace

TEST(FvWomersley, PulsatilePipe) {
  const double coarse = runWomersley(R / 4);
  const double fine = runWomersley(R / 6);
  std::printf("Womersley observed order %.2f\n", std::log(coarse / fine) / std::log(1.5));
  // the error is dominated by the faceted wall and near-wall tetrahedra (about first order)
  EXPECT_LT(fine, 0.035);
  EXPECT_LT(fine, 0.9 * coarse);
}
