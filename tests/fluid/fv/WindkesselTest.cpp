// Three-element Windkessel (RCR) outlet: p = P_c + R_p Q, C dP_c/dt = Q - (P_c - P_d) / R_d.
// * A constant inflow U A charges the compliance: P_c(t) = P_d + Q R_d + (P_0 - P_d - Q R_d)
//   exp(-t / (R_d C)) exactly, the outlet at P_c + R_p Q; first order in dt.
// * Plug flow along a slip-walled channel driven by a constant inlet pressure against the
//   Windkessel: rho L du/dt = p_in - P_c - R_p A u with the same compliance law, against the
//   ODE's solution (RK4, 20 000 steps) over 2 s: the largest errors of Q and of the outlet
//   pressure, first order in dt.
// * A step repeated from a saved state is bit-identical, the Windkessel's pressure included.
#include "FvTestMeshes.hpp"
#include "FvTestSettings.hpp"

#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/GmshReader.hpp"
#include "fluid/fv/post/PatchMeans.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

using namespace fsi::fluid::fv;

namespace {

constexpr double length = 1.0, area = 0.3 * 0.2, rho = 1.0;

WindkesselSpec rcr(double rp, double c, double rd, double pd, double p0) { return {rp, c, rd, pd, p0}; }

/// The box channel with slip walls, `inlet` on the left and a Windkessel outlet on the right.
FvSettings channel(const PatchSpec& inlet, const WindkesselSpec& w) {
  PatchSpec outlet;
  outlet.type = PatchType::PressureOutlet;
  outlet.windkessel = w;
  return test::slipChannelSettings(inlet, outlet, rho, 0.01);
}

std::filesystem::path boxMesh() {
  static const auto mesh = test::makeBoxMesh(test::scratchDir("windkessel") / "box.msh", test::BoxCells::Hexahedra, 10,
                                             3, 2, length, 0.3, 0.2);
  return mesh;
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

} // namespace

TEST(FvWindkessel, ConstantInflowChargesTheCompliance) {
  const WindkesselSpec w = rcr(10.0, 0.05, 100.0, 5.0, 20.0); // R_d C = 5 s
  PatchSpec inlet;
  inlet.type = PatchType::VelocityInlet;
  inlet.speed = 1.0;
  const double q = inlet.speed * area, t = 5.0;
  const double exact =
      w.distalPressure + q * w.distalResistance +
      (w.initialPressure - w.distalPressure - q * w.distalResistance) * std::exp(-t / (w.distalResistance * w.compliance)) +
      w.proximalResistance * q;
  std::array<double, 3> e{};
  for (int level = 0; level < 3; ++level) {
    const double dt = 0.5 / (1 << level);
    FvSettings s = channel(inlet, w);
    s.initialVelocity = Vec3(inlet.speed, 0, 0);
    FvSolver solver(std::make_unique<Mesh>(readGmshMesh(boxMesh())), s);
    for (int i = 0; i < (10 << level); ++i) ASSERT_TRUE(solver.step(dt).converged);
    EXPECT_NEAR(patchFlowRate(solver, "right"), q, 1e-9 * q);
    e[level] = std::abs(patchMeanPressure(solver, "right") - exact);
  }
  std::printf("constant inflow: outlet pressure at t = 5 s error %.3e, %.3e, %.3e (dt 0.5, 0.25, 0.125 s; exact %.6f Pa), "
              "order %.2f, %.2f\n",
              e[0], e[1], e[2], exact, order(e[0], e[1]), order(e[1], e[2]));
  EXPECT_LT(e[2], 2e-2 * std::abs(exact - w.initialPressure));
  EXPECT_GT(order(e[0], e[1]), 0.9);
  EXPECT_GT(order(e[1], e[2]), 0.9);
}

TEST(FvWindkessel, PlugFlowAgainstTheWindkessel) {
  const WindkesselSpec w = rcr(8.0, 0.02, 50.0, 0.0, 0.0); // R_d C = 1 s, inertance / R_p = 2 s
  PatchSpec inlet;
  inlet.type = PatchType::PressureInlet;
  inlet.pressure = 5.8; // steady Q = 0.1 m^3/s
  const double inertance = rho * length / area;
  // the ODE: x = (Q, P_c)
  const auto rate = [&](const std::array<double, 2>& x) {
    return std::array<double, 2>{(inlet.pressure - x[1] - w.proximalResistance * x[0]) / inertance,
                                 (x[0] - (x[1] - w.distalPressure) / w.distalResistance) / w.compliance};
  };
  // the reference at t = 0.1, 0.2, ..., 2 s
  std::array<double, 2> x{0.0, w.initialPressure};
  std::vector<std::array<double, 2>> reference; // (Q, outlet pressure)
  const int perSample = 1000;
  const double h = 0.1 / perSample;
  for (int i = 1; i <= 20 * perSample; ++i) {
    const auto add = [](const std::array<double, 2>& a, const std::array<double, 2>& b, double f) {
      return std::array<double, 2>{a[0] + f * b[0], a[1] + f * b[1]};
    };
    const auto k1 = rate(x), k2 = rate(add(x, k1, h / 2)), k3 = rate(add(x, k2, h / 2)), k4 = rate(add(x, k3, h));
    for (int k = 0; k < 2; ++k) x[k] += h / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
    if (i % perSample == 0) reference.push_back({x[0], x[1] + w.proximalResistance * x[0]});
  }
  // the largest errors over those times
  std::array<double, 3> eq{}, ep{};
  for (int level = 0; level < 3; ++level) {
    const double dt = 0.1 / (1 << level);
    FvSolver solver(std::make_unique<Mesh>(readGmshMesh(boxMesh())), channel(inlet, w));
    for (int i = 1; i <= (20 << level); ++i) {
      ASSERT_TRUE(solver.step(dt).converged);
      if (i % (1 << level) != 0) continue;
      const auto& [q, p] = reference[static_cast<std::size_t>(i / (1 << level) - 1)];
      eq[level] = std::max(eq[level], std::abs(patchFlowRate(solver, "right") - q));
      ep[level] = std::max(ep[level], std::abs(patchMeanPressure(solver, "right") - p));
    }
  }
  const double exactQ = reference.back()[0], exactP = reference.back()[1];
  double peakQ = 0.0, peakP = 0.0;
  for (const auto& [q, p] : reference) {
    peakQ = std::max(peakQ, q);
    peakP = std::max(peakP, p);
  }
  std::printf("plug flow against the Windkessel over 2 s: largest Q error %.3e, %.3e, %.3e (%.6f m^3/s at 2 s), order "
              "%.2f, %.2f; outlet pressure error %.3e, %.3e, %.3e (%.6f Pa at 2 s), order %.2f, %.2f (dt 0.1, 0.05, "
              "0.025 s; peaks %.6f m^3/s, %.6f Pa)\n",
              eq[0], eq[1], eq[2], exactQ, order(eq[0], eq[1]), order(eq[1], eq[2]), ep[0], ep[1], ep[2], exactP,
              order(ep[0], ep[1]), order(ep[1], ep[2]), peakQ, peakP);
  EXPECT_LT(eq[2], 0.04 * peakQ);
  EXPECT_LT(ep[2], 0.02 * peakP);
  for (const auto& e : {eq, ep}) {
    EXPECT_GT(order(e[0], e[1]), 0.9);
    EXPECT_GT(order(e[1], e[2]), 0.9);
  }
}

TEST(FvWindkessel, RepeatedStepIsBitIdentical) {
  PatchSpec inlet;
  inlet.type = PatchType::PressureInlet;
  inlet.pressure = 5.8;
  FvSolver solver(std::make_unique<Mesh>(readGmshMesh(boxMesh())), channel(inlet, rcr(8.0, 0.02, 50.0, 0.0, 1.0)));
  for (int i = 0; i < 5; ++i) solver.step(0.05);
  const FvSolver::State saved = solver.saveState();
  solver.step(0.05);
  const double p1 = patchMeanPressure(solver, "right");
  const Eigen::VectorXd phi1 = solver.faceFlux();
  solver.step(0.05); // the Windkessel moves on once more
  EXPECT_NE(patchMeanPressure(solver, "right"), p1);
  solver.restoreState(saved);
  solver.step(0.05);
  EXPECT_EQ(patchMeanPressure(solver, "right"), p1);
  EXPECT_TRUE(solver.faceFlux() == phi1);
}
