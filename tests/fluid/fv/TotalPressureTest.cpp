// Pressure-driven plug flow along a channel with slip walls (symmetry planes all round), from
// rest, against a static 0 at the outlet. A column of length L obeys rho L du/dt = p_in - 0:
// * static inlet p0: u = p0 t / (rho L);
// * total-pressure inlet p0: rho L du/dt = p0 - rho u^2 / 2, u = U tanh(U t / (2 L)) with
//   U = sqrt(2 p0 / rho), settling at U (Bernoulli).
// Both transients converge at second order in dt; the steady flow is U everywhere with zero
// static pressure.
#include "FvTestMeshes.hpp"
#include "FvTestSettings.hpp"

#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/GmshReader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

using namespace fsi::fluid::fv;

namespace {

constexpr double length = 1.0, p0 = 0.5, rho = 1.0; // U = 1 m/s

FvSettings channelWithSlipWalls(bool total) {
  PatchSpec inlet;
  inlet.type = PatchType::PressureInlet;
  inlet.pressure = p0;
  inlet.totalPressure = total;
  PatchSpec outlet;
  outlet.type = PatchType::PressureOutlet;
  return test::slipChannelSettings(inlet, outlet, rho, 0.01);
}

double meanVelocity(const FvSolver& solver) { return solver.velocity().col(0).mean(); }

/// Errors of the mean velocity at t = 2 s against `exact` for steps of 0.1, 0.05 and 0.025 s.
std::array<double, 3> errorsAtTwoSeconds(const std::filesystem::path& mesh, bool total, double exact) {
  std::array<double, 3> e{};
  for (int level = 0; level < 3; ++level) {
    const double dt = 0.1 / (1 << level);
    FvSolver solver(std::make_unique<Mesh>(readGmshMesh(mesh)), channelWithSlipWalls(total));
    for (int i = 0; i < (20 << level); ++i) EXPECT_TRUE(solver.step(dt).converged);
    e[level] = std::abs(meanVelocity(solver) - exact);
  }
  std::printf("%s inlet: u(2 s) error %.3e, %.3e, %.3e (dt 0.1, 0.05, 0.025 s; exact %.6f m/s), order %.2f, %.2f\n",
              total ? "total-pressure" : "static-pressure", e[0], e[1], e[2], exact, std::log2(e[0] / e[1]),
              std::log2(e[1] / e[2]));
  return e;
}

} // namespace

TEST(FvTotalPressure, PlugFlowReachesBernoulliSpeed) {
  const auto dir = test::scratchDir("total_pressure");
  const auto mesh = test::makeBoxMesh(dir / "box.msh", test::BoxCells::Hexahedra, 10, 3, 2, length, 0.3, 0.2);
  const double U = std::sqrt(2.0 * p0 / rho);
  for (bool total : {false, true}) {
    const double exact = total ? U * std::tanh(U * 2.0 / (2.0 * length)) : p0 * 2.0 / (rho * length);
    const auto e = errorsAtTwoSeconds(mesh, total, exact);
    EXPECT_LT(e[2], 2e-3 * exact) << (total ? "total" : "static");
    EXPECT_GT(std::log2(e[0] / e[1]), 1.8) << (total ? "total" : "static");
    EXPECT_GT(std::log2(e[1] / e[2]), 1.8) << (total ? "total" : "static");
  }
  // steady, at an inlet Courant number of 1 (the dynamic head is explicit: stable below 2)
  FvSolver solver(std::make_unique<Mesh>(readGmshMesh(mesh)), channelWithSlipWalls(true));
  for (int i = 0; i < 200; ++i) solver.step(0.1);
  EXPECT_LT((solver.velocity().col(0).array() - U).abs().maxCoeff(), 1e-6 * U);
  EXPECT_LT(solver.pressure().cwiseAbs().maxCoeff(), 1e-6 * p0);
}
