// Flow on a moving mesh: a steady plane Poiseuille flow stays steady while the mesh moves across
// it (convection by the flux relative to the mesh), and a window repeated on a moving mesh is
// bit-identical.
#include "FvTestMeshes.hpp"
#include "FvTestSettings.hpp"

#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/GmshReader.hpp"
#include "fluid/fv/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace fsi::fluid::fv;

namespace {

constexpr double H = 1.0, Lx = 2.0, W = 0.5, mu = 0.1, umax = 1.0;

FvSettings channelSettings() {
  FvSettings s = test::channelSettings(H, mu, umax);
  s.pressureSolver = "cholmod";
  return s;
}

/// Volume-weighted L2 error of u_x in the middle half of the channel, relative to Umax.
double profileError(const FvSolver& solver) {
  const Mesh& m = solver.mesh();
  double e2 = 0, vol = 0;
  for (int c = 0; c < m.nCells(); ++c) {
    const Vec3& x = m.cellCentres()[c];
    if (x.x() < 0.25 * Lx || x.x() > 0.75 * Lx) continue;
    const double eta = 2.0 * x.y() / H - 1.0, v = m.cellVolumes()[c];
    e2 += v * std::pow(solver.velocity()(c, 0) - umax * (1.0 - eta * eta), 2);
    vol += v;
  }
  return std::sqrt(e2 / vol) / umax;
}

/// Points displaced across the channel by a * sin(pi y / H) sin(pi x / Lx): zero on the walls,
/// the inlet and the outlet, in the symmetry planes.
std::vector<Vec3> displaced(const std::vector<Vec3>& ref, double a) {
  std::vector<Vec3> pts = ref;
  for (Vec3& p : pts) p.y() += a * std::sin(std::numbers::pi * p.y() / H) * std::sin(std::numbers::pi * p.x() / Lx);
  return pts;
}

std::unique_ptr<Mesh> channelMesh(int n) {
  const auto dir = test::scratchDir("moving_channel");
  return std::make_unique<Mesh>(readGmshMesh(
      test::makeBoxMesh(dir / "box.msh", test::BoxCells::Tetrahedra, 2 * n, n, std::max(1, n / 2), Lx, H, W)));
}

} // namespace

TEST(FvMovingMesh, SteadyChannelFlowStaysSteadyAsTheMeshMovesAcrossIt) {
  auto mesh = channelMesh(6);
  const std::vector<Vec3> ref = mesh->points();
  FvSolver solver(std::move(mesh), channelSettings());
  for (int i = 0; i < 60; ++i) EXPECT_TRUE(solver.step(0.2).converged);
  const double still = profileError(solver);
  // one period of a cross-channel oscillation of 0.05 H amplitude; the mesh speed (up to 0.1 Umax)
  // is comparable with the velocity differences across a cell. Measured: profile error 7.10e-3 at
  // rest, at most 1.08e-2 while moving (1.34e-2, 1.03e-2, 8.8e-3, 8.4e-3 with 40, 80, 160, 320
  // steps per period; 4.2e-2 with 40 steps when the mesh flux is left out of the convecting flux).
  const int steps = 100;
  const double period = 3.0, dt = period / steps;
  double worst = 0.0;
  for (int i = 1; i <= steps; ++i) {
    solver.movePoints(displaced(ref, 0.05 * H * std::sin(2.0 * std::numbers::pi * i / steps)));
    EXPECT_TRUE(solver.step(dt).converged);
    worst = std::max(worst, profileError(solver));
  }
  std::printf("channel on tetrahedra: profile error %.3e at rest, at most %.3e while the mesh moves across the flow\n",
              still, worst);
  EXPECT_LT(worst, 1.5 * still);
}

namespace {

FvSettings plateSettings(const std::string& pressureSolver) {
  FvSettings s = test::plateSlabSettings(0.1);
  s.pressureSolver = pressureSolver;
  s.pressureTolerance = 1e-10;
  return s;
}

struct Snapshot {
  VectorField u;
  Eigen::VectorXd p, phi;
  std::vector<Vec3> points;
  bool operator==(const Snapshot& o) const { return u == o.u && p == o.p && phi == o.phi && points == o.points; }
};

Snapshot snapshotOf(const FvSolver& s) { return {s.velocity(), s.pressure(), s.faceFlux(), s.mesh().points()}; }

} // namespace

// The window's state is saved, the window solved, repeated with other kinematics (a coupling
// iterate), and repeated with the first kinematics again: the result is the first, bit for bit.
TEST(FvMovingMesh, RepeatedWindowIsBitIdentical) {
  const auto dir = test::scratchDir("moving_repeat");
  const auto file = test::makePlateMesh(dir, {{"angle_deg", 30.0}, {"h_plate", 0.4e-3}, {"h_far", 2e-3}});
  for (const std::string kind : {"cholmod", "amg"}) {
    FvSolver solver(std::make_unique<Mesh>(loadMesh(file)), plateSettings(kind));
    const double dt = 1e-3, degree = std::numbers::pi / 180.0;
    for (int i = 1; i <= 3; ++i) { // BDF2 history with the mesh moving
      solver.moveBodies({{(30.0 + 0.5 * i) * degree, 0.5 * degree / dt}});
      solver.step(dt);
    }
    const FvSolver::State saved = solver.saveState();
    solver.moveBodies({{32.0 * degree, 0.5 * degree / dt}});
    solver.step(dt);
    const Snapshot first = snapshotOf(solver);
    solver.restoreState(saved);
    solver.moveBodies({{33.5 * degree, 2.0 * degree / dt}});
    solver.step(dt);
    EXPECT_FALSE(snapshotOf(solver) == first) << kind; // another iterate, another result
    solver.restoreState(saved);
    solver.moveBodies({{32.0 * degree, 0.5 * degree / dt}});
    solver.step(dt);
    EXPECT_TRUE(snapshotOf(solver) == first) << kind;
  }
}
