// Pressure differences across a hinged plate near the mid-point of its tip edge: a pressure
// field that takes one value on each side of the plate's mid-plane gives the difference of the
// two exactly, at the mesh angle and after the plate turned (the point and its normal turn with
// the plate), and a point away from the plate is refused with the section named.
#include "FvTestMeshes.hpp"
#include "FvTestSettings.hpp"

#include "common/Error.hpp"
#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/MeshLoader.hpp"
#include "fluid/fv/post/PressureDifferences.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace fsi::fluid::fv;

namespace {

constexpr double degree = std::numbers::pi / 180.0, chord = 8e-3, span = 1e-3;

/// The plate's direction from the hinge, and the normal of its side toward +x, at `angle` [rad].
Vec3 along(double angle) { return {std::sin(angle), std::cos(angle), 0.0}; }
Vec3 across(double angle) { return {std::cos(angle), -std::sin(angle), 0.0}; }

/// Pressure `outer` on the +x side of the plate's mid-plane at `angle`, `inner` on the other.
void setSides(FvSolver& solver, double angle, double outer, double inner) {
  Eigen::VectorXd p(solver.mesh().nCells());
  for (int c = 0; c < solver.mesh().nCells(); ++c)
    p[c] = solver.mesh().cellCentres()[c].dot(across(angle)) > 0 ? outer : inner;
  solver.setPressure(p);
}

} // namespace

TEST(FvPressureDifferences, TipEdgeFollowsThePlate) {
  const auto dir = test::scratchDir("pressure_difference");
  const auto file = test::makePlateMesh(dir, {{"angle_deg", 30.0}, {"h_plate", 0.2e-3}, {"h_far", 2e-3}});
  FvSolver solver(std::make_unique<Mesh>(loadMesh(file)), test::plateSlabSettings(0.0));
  const double a0 = 30.0 * degree;
  PressureDifferenceSpec tip{"plate", "tip", chord * along(a0) + Vec3(0, 0, 0.5 * span), across(a0), 0.5e-3, a0};
  PressureDifferenceSpec middle{"plate", "middle", 0.5 * chord * along(a0) + Vec3(0, 0, 0.5 * span), -across(a0),
                                0.3e-3, a0};
  const PressureDifferences differences({tip, middle}, solver);
  setSides(solver, a0, 250.0, -70.0);
  auto dp = differences.sample(solver);
  ASSERT_EQ(dp.size(), 2u);
  EXPECT_NEAR(dp[0], 320.0, 1e-9);
  EXPECT_NEAR(dp[1], -320.0, 1e-9); // the other side named outer
  // turned by 25 deg: the faces near the turned point, on the sides of the turned normal
  const double a1 = 55.0 * degree;
  solver.moveBodies({{a1, 0.0}});
  setSides(solver, a1, 40.0, 100.0);
  dp = differences.sample(solver);
  EXPECT_NEAR(dp[0], -60.0, 1e-9);
  EXPECT_NEAR(dp[1], 60.0, 1e-9);
  // the field of the mesh angle no longer splits the turned plate's sides
  setSides(solver, a0, 250.0, -70.0);
  EXPECT_GT(std::abs(differences.sample(solver)[0] - 320.0), 1.0);
  // on a mesh made anew at 55 deg (the solver's mesh angle is then 55 deg), and turned on to 70 deg
  auto remade = std::make_unique<Mesh>(
      loadMesh(test::makePlateMesh(dir, {{"angle_deg", 55.0}, {"h_plate", 0.2e-3}, {"h_far", 2e-3}})));
  MeshFields fields{VectorField::Zero(remade->nCells(), 3), Eigen::VectorXd::Zero(remade->nCells())};
  solver.replaceMesh(std::move(remade), fields, 1e-3);
  ASSERT_NEAR(solver.meshAngles()[0], a1, 1e-12);
  const double a2 = 70.0 * degree;
  solver.moveBodies({{a2, 0.0}});
  setSides(solver, a2, 15.0, -5.0);
  dp = differences.sample(solver);
  EXPECT_NEAR(dp[0], 20.0, 1e-9);
  EXPECT_NEAR(dp[1], -20.0, 1e-9);

  PressureDifferenceSpec away{"plate", "away", Vec3(-5e-3, 0, 0.5 * span), across(a0), 0.5e-3, a0};
  try {
    PressureDifferences bad({away}, solver);
    FAIL() << "a point away from the plate was accepted";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("[fluid.bodies.plate.pressure_difference.away]"), std::string::npos)
        << e.what();
  }
}
