// Explicit face terms blended out by the Courant number (fvc::courantBlendWeights): the convection
// correction to upwind, the carried-over Rhie-Chow flux.
#include "FvTestMeshes.hpp"

#include "fluid/fv/Fvc.hpp"
#include "fluid/fv/GmshReader.hpp"
#include "fluid/fv/Gradient.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsi::fluid::fv;

namespace {

/// Uniform flow U along x through a box of n^3 cubes of side h: every cell's Courant number,
/// 0.5 sum|flux| dt / V, is U dt / h (its two x faces carry U h^2 each).
struct UniformBox {
  Mesh mesh;
  Eigen::VectorXd flux;
  double h;
  explicit UniformBox(int n)
      : mesh(readGmshMesh(test::makeBoxMesh(test::scratchDir("blend") / "box.msh", test::BoxCells::Hexahedra, n, n,
                                            n, 1.0, 1.0, 1.0))),
        flux(mesh.nFaces()), h(1.0 / n) {
    for (int f = 0; f < mesh.nFaces(); ++f) flux[f] = mesh.faceAreas()[f].x(); // U = 1 m/s
  }
  /// The cells' Courant numbers of the flux over a step dt [s].
  Eigen::VectorXd courant(double dt) const { return fvc::courantNumbers(mesh, flux, dt); }
  /// Doubles the flux through every face of cell 0, the inlet corner: at dt = 1.2 h its Courant
  /// number is 0.5 (2 + 2) h^2 dt / h^3 = 2.4, its downstream neighbour's 1.8, the others' 1.2.
  void doubleCornerFlux() {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    for (int f = 0; f < mesh.nFaces(); ++f)
      if (own[f] == 0 || (f < mesh.nInternalFaces() && nei[f] == 0)) flux[f] *= 2.0;
  }
};

} // namespace

TEST(FvConvectionBlend, WeightsFollowTheCourantNumber) {
  const UniformBox box(6);
  const double from = 2.0, to = 4.0;
  for (const auto& [courant, weight] : {std::pair{1.0, 1.0}, {2.0, 1.0}, {3.0, 0.5}, {3.5, 0.25}, {4.0, 0.0}, {9.0, 0.0}}) {
    const double dt = courant * box.h; // U = 1
    const Eigen::VectorXd w = fvc::courantBlendWeights(box.mesh, box.courant(dt), from, to);
    for (int f = 0; f < box.mesh.nInternalFaces(); ++f)
      ASSERT_NEAR(w[f], weight, 1e-12) << "Courant " << courant << ", face " << f;
  }
}

TEST(FvConvectionBlend, AFaceTakesTheLargerCourantNumberOfItsCells) {
  UniformBox box(6);
  box.doubleCornerFlux(); // with the blend from 2 to 4 only the corner cell's faces are weighted
  const int cell = 0;
  const double dt = 1.2 * box.h;
  const auto& own = box.mesh.owner();
  const auto& nei = box.mesh.neighbour();
  const int nif = box.mesh.nInternalFaces();
  ASSERT_LT(box.mesh.cellCentres()[cell].x(), box.h);
  const Eigen::VectorXd w = fvc::courantBlendWeights(box.mesh, box.courant(dt), 2.0, 4.0);
  int weighted = 0;
  for (int f = 0; f < nif; ++f) {
    const bool touches = own[f] == cell || nei[f] == cell;
    EXPECT_NEAR(w[f], touches ? 0.8 : 1.0, 1e-12) << f;
    weighted += touches;
  }
  EXPECT_EQ(weighted, 3); // a corner cell has three internal faces
}

TEST(FvConvectionBlend, ABoundaryFaceTakesItsOwnersCourantNumber) {
  UniformBox box(6);
  box.doubleCornerFlux(); // the corner's boundary faces weigh 0.8 from 2 to 4, every other one 1
  const int cell = 0;
  const double dt = 1.2 * box.h;
  const auto& own = box.mesh.owner();
  const int nif = box.mesh.nInternalFaces();
  const Eigen::VectorXd w = fvc::courantBlendWeights(box.mesh, box.courant(dt), 2.0, 4.0);
  int weighted = 0;
  for (int f = nif; f < box.mesh.nFaces(); ++f) {
    EXPECT_NEAR(w[f], own[f] == cell ? 0.8 : 1.0, 1e-12) << f;
    weighted += own[f] == cell;
  }
  EXPECT_EQ(weighted, 3); // and three boundary faces
}

TEST(FvConvectionBlend, WeightsScaleTheCorrectionFaceByFace) {
  const auto dir = test::scratchDir("blend_tets");
  const Mesh m = readGmshMesh(test::makeBoxMesh(dir / "box.msh", test::BoxCells::Tetrahedra, 5, 5, 5, 1.0, 1.0, 1.0));
  Eigen::VectorXd u(m.nCells()), flux(m.nFaces()), boundary(m.nBoundaryFaces());
  for (int c = 0; c < m.nCells(); ++c) u[c] = std::sin(3.0 * m.cellCentres()[c].x()) + m.cellCentres()[c].y();
  for (int f = 0; f < m.nFaces(); ++f) flux[f] = m.faceAreas()[f].dot(Vec3(1.0, 0.3, -0.2));
  for (int f = m.nInternalFaces(); f < m.nFaces(); ++f)
    boundary[f - m.nInternalFaces()] = std::sin(3.0 * m.faceCentres()[f].x()) + m.faceCentres()[f].y();
  const GradField g = Gradient(m, GradientScheme::Gauss)(u, boundary);
  const auto scheme = ConvectionScheme::LinearUpwind;
  const Eigen::VectorXd full = fvc::convectionCorrection(m, flux, u, g, scheme);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(m.nFaces());
  EXPECT_EQ(fvc::convectionCorrection(m, flux, u, g, scheme, &ones), full); // bit for bit
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(m.nFaces());
  EXPECT_EQ(fvc::convectionCorrection(m, flux, u, g, scheme, &zeros), Eigen::VectorXd::Zero(m.nCells()));
  const Eigen::VectorXd halves = Eigen::VectorXd::Constant(m.nFaces(), 0.5);
  EXPECT_LT((fvc::convectionCorrection(m, flux, u, g, scheme, &halves) - 0.5 * full).lpNorm<Eigen::Infinity>(),
            1e-14 * full.lpNorm<Eigen::Infinity>());
  EXPECT_GT(full.lpNorm<Eigen::Infinity>(), 0.0);
}
