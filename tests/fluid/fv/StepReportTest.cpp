// The figures of a time step's report against the fields the step left.
#include "FvTestMeshes.hpp"
#include "FvTestSettings.hpp"

#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/GmshReader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace fsi::fluid::fv;

// lid-driven cavity, two steps: the largest Courant number 0.5 sum |phi_f| dt / V and its cell
TEST(FvStepReport, NamesTheCellOfTheLargestCourantNumber) {
  const auto dir = test::scratchDir("stepReport");
  auto mesh = std::make_unique<Mesh>(
      readGmshMesh(test::makeBoxMesh(dir / "cavity.msh", test::BoxCells::Hexahedra, 8, 8, 1, 1.0, 1.0, 0.1)));
  const FvSettings s = test::cavitySettings(0.01);
  FvSolver solver(std::move(mesh), s);
  const double dt = 0.05;
  solver.step(dt);
  const StepReport rep = solver.step(dt);
  const Mesh& m = solver.mesh();
  std::vector<double> sumAbs(m.nCells(), 0.0);
  for (int f = 0; f < m.nFaces(); ++f) {
    sumAbs[m.owner()[f]] += std::abs(solver.faceFlux()[f]);
    if (f < m.nInternalFaces()) sumAbs[m.neighbour()[f]] += std::abs(solver.faceFlux()[f]);
  }
  int worst = 0;
  for (int c = 1; c < m.nCells(); ++c)
    if (sumAbs[c] / m.cellVolumes()[c] > sumAbs[worst] / m.cellVolumes()[worst]) worst = c;
  EXPECT_NEAR(rep.courant, 0.5 * sumAbs[worst] * dt / m.cellVolumes()[worst], 1e-12 * rep.courant);
  EXPECT_GT(rep.courant, 0.0);
  EXPECT_LT((rep.courantAt - m.cellCentres()[worst]).norm(), 1e-12);
  EXPECT_GT(rep.courantAt.y(), 0.5); // under the moving lid
}
