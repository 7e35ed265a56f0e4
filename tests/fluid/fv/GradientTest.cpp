// Cell gradients on tetrahedra: the skewness-corrected Gauss gradient against the plain one; the
// threaded face sums against the serial face loop.
#include "FvTestMeshes.hpp"

#include "fluid/fv/Fvc.hpp"
#include "fluid/fv/Gradient.hpp"
#include "fluid/fv/GmshReader.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <utility>

using namespace fsi::fluid::fv;

namespace {

/// Root-mean-square and largest |grad - exact| / |exact| over the cells with no boundary face.
std::pair<double, double> interiorError(const Mesh& m, const GradField& g, const Vec3& exact) {
  std::vector<char> boundary(m.nCells(), 0);
  for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) boundary[m.owner()[f]] = 1;
  double worst = 0.0, sum = 0.0;
  int n = 0;
  for (int c = 0; c < m.nCells(); ++c) {
    if (boundary[c]) continue;
    const double e = (g.row(c).transpose() - exact).norm() / exact.norm();
    worst = std::max(worst, e);
    sum += e * e;
    ++n;
  }
  return {std::sqrt(sum / n), worst};
}

} // namespace

TEST(FvGradient, CorrectedGaussCutsTheGaussErrorForALinearFieldOnTetrahedra) {
  const auto dir = test::scratchDir("gradient");
  const Mesh m = readGmshMesh(test::makeBoxMesh(dir / "box.msh", test::BoxCells::Tetrahedra, 6, 6, 6, 1.0, 1.0, 1.0));
  const Vec3 slope(1.0, -2.0, 0.5);
  Eigen::VectorXd cell(m.nCells()), boundary(m.nBoundaryFaces());
  for (int c = 0; c < m.nCells(); ++c) cell[c] = 3.0 + slope.dot(m.cellCentres()[c]);
  for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) boundary[f - m.nInternalFaces()] = 3.0 + slope.dot(m.faceCentres()[f]);
  const Gradient gauss(m, GradientScheme::Gauss);
  const Gradient leastSquares(m, GradientScheme::LeastSquares);
  const auto [plain, plainWorst] = interiorError(m, gauss(cell, boundary), slope);
  const auto [corrected, correctedWorst] = interiorError(m, gauss.correctedGauss(cell, boundary), slope);
  const auto [fit, fitWorst] = interiorError(m, leastSquares(cell, boundary), slope);
  std::printf("linear field on %d tetrahedra, interior gradient error rms / largest: Gauss %.3e / %.3e, corrected "
              "Gauss %.3e / %.3e, least squares %.3e / %.3e\n", m.nCells(), plain, plainWorst, corrected,
              correctedWorst, fit, fitWorst);
  EXPECT_LT(fitWorst, 1e-12);
  EXPECT_GT(plain, 0.2); // the plain Gauss gradient is inconsistent on skewed cells
  EXPECT_LT(corrected, 0.4 * plain);
  EXPECT_LT(correctedWorst, 0.5 * plainWorst);
  // given the plain Gauss gradient, the same result
  const GradField given = gauss(cell, boundary);
  EXPECT_EQ(gauss.correctedGauss(cell, boundary, &given), gauss.correctedGauss(cell, boundary));
}

// The threaded Gauss gradient and divergence are the serial loop over the faces bit for bit, on
// one thread and on two (a mesh above the threading threshold of 20000 cells).
TEST(FvGradient, GaussAndDivergenceAreTheFaceLoopSumsOnAnyThreadCount) {
  const auto dir = test::scratchDir("gradient_threads");
  const Mesh m = readGmshMesh(test::makeBoxMesh(dir / "box.msh", test::BoxCells::Tetrahedra, 17, 17, 17, 1.0, 1.0, 1.0));
  ASSERT_GT(m.nCells(), 20000);
  const int nif = m.nInternalFaces();
  Eigen::VectorXd cell(m.nCells()), boundary(m.nBoundaryFaces()), flux(m.nFaces());
  for (int c = 0; c < m.nCells(); ++c) cell[c] = std::sin(7.0 * m.cellCentres()[c].x()) * m.cellCentres()[c].y();
  for (int f = nif; f < m.nFaces(); ++f) boundary[f - nif] = std::cos(3.0 * m.faceCentres()[f].z());
  for (int f = 0; f < m.nFaces(); ++f) flux[f] = std::sin(11.0 * m.faceCentres()[f].norm());
  GradField serial = GradField::Zero(m.nCells(), 3);
  Eigen::VectorXd divSerial = Eigen::VectorXd::Zero(m.nCells());
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  for (int f = 0; f < nif; ++f) {
    const double pf = m.weights()[f] * cell[own[f]] + (1.0 - m.weights()[f]) * cell[nei[f]];
    serial.row(own[f]) += pf * m.faceAreas()[f].transpose();
    serial.row(nei[f]) -= pf * m.faceAreas()[f].transpose();
    divSerial[own[f]] += flux[f];
    divSerial[nei[f]] -= flux[f];
  }
  for (int f = nif; f < m.nFaces(); ++f) {
    serial.row(own[f]) += boundary[f - nif] * m.faceAreas()[f].transpose();
    divSerial[own[f]] += flux[f];
  }
  for (int c = 0; c < m.nCells(); ++c) serial.row(c) /= m.cellVolumes()[c];
  const Gradient gauss(m, GradientScheme::Gauss);
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    EXPECT_EQ(gauss(cell, boundary), serial) << threads << " threads";
    EXPECT_EQ(fvc::div(m, flux), divSerial) << threads << " threads";
  }
  omp_set_num_threads(saved);
}
