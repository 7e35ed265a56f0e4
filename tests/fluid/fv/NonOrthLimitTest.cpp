// The limited non-orthogonal correction (OpenFOAM's `limited` laplacian schemes): on a tetrahedral
// box with a random field and random cell gradients, every face's correction is the unlimited one
// clamped to ratio times the orthogonal part |S|^2/(d.S) |x_N - x_P|; a large ratio changes nothing.
#include "FvTestMeshes.hpp"

#include "fluid/fv/Fvc.hpp"
#include "fluid/fv/GmshReader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fsi::fluid::fv;

TEST(FvNonOrthLimit, CorrectionIsClampedToTheOrthogonalPart) {
  const Mesh m = readGmshMesh(
      test::makeBoxMesh(test::scratchDir("non_orth_limit") / "box.msh", test::BoxCells::Tetrahedra, 4, 4, 4, 1, 1, 1));
  ASSERT_GT(m.quality().maxNonOrthogonality, 20.0);
  std::srand(7);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(m.nCells());
  const GradField g = 10.0 * GradField::Random(m.nCells(), 3);
  Eigen::VectorXd free, limited, loose;
  const Eigen::VectorXd sFree = fvc::nonOrthFlux(m, g, &free);
  const double ratio = 0.5;
  const Eigen::VectorXd sLimited = fvc::nonOrthFlux(m, g, &limited, {&x, ratio});
  fvc::nonOrthFlux(m, g, &loose, {&x, 1e30});
  int clamped = 0;
  for (int f = 0; f < m.nInternalFaces(); ++f) {
    const double bound = ratio * m.deltaCoeffArea()[f] * std::abs(x[m.neighbour()[f]] - x[m.owner()[f]]);
    EXPECT_EQ(limited[f], std::clamp(free[f], -bound, bound)) << f;
    EXPECT_EQ(loose[f], free[f]) << f;
    if (std::abs(free[f]) > bound) ++clamped;
  }
  EXPECT_GT(clamped, 0); // the random gradients exceed the bound on some faces
  EXPECT_LT(clamped, m.nInternalFaces());
  // the cell sums are those of the face values
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(m.nCells());
  for (int f = 0; f < m.nInternalFaces(); ++f) {
    sum[m.owner()[f]] += limited[f];
    sum[m.neighbour()[f]] -= limited[f];
  }
  EXPECT_LT((sum - sLimited).cwiseAbs().maxCoeff(), 1e-12 * sFree.cwiseAbs().maxCoeff());
}
