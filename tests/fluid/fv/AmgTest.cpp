// AMG-preconditioned CG for the pressure matrix: agrees with the direct solve, converges in few
// iterations independently of the mesh size, and is the same on 1 and 2 threads; a reduced
// solve stops at its fraction of the initial residual.
#include "FvTestMeshes.hpp"

#include "fluid/fv/Amg.hpp"
#include "fluid/fv/Fvm.hpp"
#include "fluid/fv/GmshReader.hpp"
#include "fluid/fv/LinearSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

namespace fsi::fluid::fv {
namespace {

/// Pressure-like matrix: Laplacian with the outlet faces fixed (as FvSolver builds it).
SparseMatrixRM pressureMatrix(const Mesh& m) {
  FvMatrix a = fvm::laplacian(m, 1.0, 1);
  const Patch& out = m.patches()[m.findPatch("outlet")];
  for (int f = out.start; f < out.end(); ++f) a.diag[m.owner()[f]] += m.deltaCoeffArea()[f];
  SparseMatrixRM s;
  MatrixPattern(m).fill(a, s);
  return s;
}

/// Right-hand side of the test solves: a smooth source times the cell volumes.
Eigen::VectorXd smoothSource(const Mesh& m) {
  Eigen::VectorXd b(m.nCells());
  for (int c = 0; c < m.nCells(); ++c) b[c] = m.cellVolumes()[c] * std::sin(3.0 * m.cellCentres()[c].x());
  return b;
}

int amgIterations(double h, int threads, Eigen::VectorXd* solution = nullptr) {
  const auto dir = test::scratchDir("amg_" + std::to_string(h));
  const Mesh m = readGmshMesh(test::makePipeMesh(dir / "pipe.msh", 0.5, 2.0, h));
  const SparseMatrixRM a = pressureMatrix(m);
  const Eigen::VectorXd b = smoothSource(m);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  const AmgPreconditioner amg(a);
  EXPECT_GE(amg.levels(), 2);
  EXPECT_LT(amg.operatorComplexity(), 2.5);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.nCells());
  const CgResult r = amgCg(a, amg, b, x, 1e-10, 200);
  omp_set_num_threads(saved);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((b - a * x).norm() / b.norm(), 1.1e-10);
  PressureSolver direct(PressureSolver::Kind::Cholmod, 0, 0);
  direct.setMatrix(a);
  Eigen::VectorXd xd = Eigen::VectorXd::Zero(m.nCells());
  direct.solve(b, xd);
  EXPECT_LT((x - xd).norm() / xd.norm(), 1e-8);
  if (solution) *solution = x;
  return r.iterations;
}

TEST(FvAmg, AgreesWithCholmodAndScales) {
  const int coarse = amgIterations(0.15, 1);
  const int fine = amgIterations(0.075, 1);
  RecordProperty("iterations_h0.15", coarse);
  RecordProperty("iterations_h0.075", fine);
  EXPECT_LE(coarse, 25);
  EXPECT_LE(fine, 25); // roughly mesh-independent (8x the cells)
}

TEST(FvAmg, SameOnTwoThreads) {
  Eigen::VectorXd x1, x2;
  const int i1 = amgIterations(0.1, 1, &x1);
  const int i2 = amgIterations(0.1, 2, &x2);
  EXPECT_EQ(i1, i2);
  EXPECT_LT((x1 - x2).norm() / x1.norm(), 1e-9);
}

// A reduced solve stops once its residual is the given fraction of the initial one, with fewer
// iterations than a full one; a full solve from there reaches the tolerance.
TEST(FvAmg, ReducedSolveStopsAtItsFraction) {
  const auto dir = test::scratchDir("amg_reduced");
  const Mesh m = readGmshMesh(test::makePipeMesh(dir / "pipe.msh", 0.5, 2.0, 0.1));
  const SparseMatrixRM a = pressureMatrix(m);
  const Eigen::VectorXd b = smoothSource(m);
  PressureSolver solver(PressureSolver::Kind::Amg, 1e-10, 200);
  solver.setMatrix(a);
  Eigen::VectorXd full = Eigen::VectorXd::Zero(m.nCells());
  const SolveStatus whole = solver.solve(b, full);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(m.nCells(), 0.01); // not the zero guess
  const SolveStatus reduced = solver.solveReduced(b, x, 1e-2);
  RecordProperty("iterations_full", whole.iterations);
  RecordProperty("iterations_reduced", reduced.iterations);
  EXPECT_TRUE(reduced.converged);
  EXPECT_GT(reduced.initialResidual, 0.0);
  EXPECT_LE((b - a * x).norm() / b.norm(), 1.01e-2 * reduced.initialResidual);
  EXPECT_GT((b - a * x).norm() / b.norm(), 1e-10);
  EXPECT_LT(reduced.iterations, whole.iterations / 2);
  const SolveStatus rest = solver.solve(b, x);
  EXPECT_TRUE(rest.converged);
  EXPECT_LT((b - a * x).norm() / b.norm(), 1.1e-10);
  EXPECT_LT((x - full).norm() / full.norm(), 1e-8);
}

} // namespace
} // namespace fsi::fluid::fv
