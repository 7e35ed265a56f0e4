// DFG benchmark 2D-1 (Schaefer & Turek 1996): steady flow past a cylinder at Re = 20 on a
// one-cell-thick prism slab; reference c_D = 5.5795, c_L = 0.010618, delta p = 0.11752 Pa.
#include "FvTestMeshes.hpp"

#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/GmshReader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsi::fluid::fv;

TEST(FvCylinder, Dfg2D1) {
  const double thickness = 0.01, D = 0.1, H = 0.41, um = 0.3, ubar = 2.0 / 3.0 * um;
  const auto dir = test::scratchDir("dfg2d1");
  auto mesh = std::make_unique<Mesh>(readGmshMesh(test::makeCylinderChannelMesh(dir / "dfg.msh", 0.02, 0.004, thickness)));
  const int cells = mesh->nCells();
  FvSettings s;
  s.density = 1.0;
  s.viscosity = 1e-3;
  PatchCondition inlet;
  inlet.type = PatchType::VelocityInlet;
  inlet.profile = InletProfile::ParabolicChannel;
  inlet.speed = um;
  inlet.centre = Vec3(0, H / 2, 0);
  inlet.radius = H / 2;
  inlet.across = Vec3::UnitY();
  PatchCondition outlet;
  outlet.type = PatchType::PressureOutlet;
  PatchCondition sides;
  sides.type = PatchType::Empty;
  s.patches = {{"inlet", inlet}, {"outlet", outlet}, {"walls", {}}, {"cylinder", {}}, {"sides", sides}};
  FvSolver solver(std::move(mesh), s);
  double cd = 0, cl = 0, cdPrev = 1e9;
  for (int i = 0; i < 1000; ++i) {
    const auto rep = solver.step(0.05);
    ASSERT_TRUE(rep.converged);
    const PatchLoads l = solver.loads("cylinder", Vec3(0.2, 0.2, 0), Vec3::UnitZ());
    const double q = 0.5 * s.density * ubar * ubar * D * thickness;
    cd = l.force().x() / q;
    cl = l.force().y() / q;
    if (i > 100 && std::abs(cd - cdPrev) < 1e-7) break;
    cdPrev = cd;
  }
  const std::vector<Vec3> pts{{0.15, 0.2, thickness / 2}, {0.25, 0.2, thickness / 2}};
  const auto v = solver.sample(pts, {solver.findCell(pts[0]), solver.findCell(pts[1])});
  const double dp = v[0].pressure - v[1].pressure;
  const PatchLoads l = solver.loads("cylinder", Vec3(0.2, 0.2, 0), Vec3::UnitZ());
  std::printf("DFG 2D-1 (%d prisms, t = %.2f): c_D = %.4f (5.5795, %+.2f %%), c_L = %.5f (0.010618), dp = %.5f "
              "(0.11752, %+.2f %%); viscous share of drag %.1f %%\n",
              cells, solver.time(), cd, 100 * (cd / 5.5795 - 1), cl, dp, 100 * (dp / 0.11752 - 1),
              100 * l.forceViscous.x() / l.force().x());
  EXPECT_NEAR(cd, 5.5795, 0.01 * 5.5795);
  EXPECT_NEAR(cl, 0.010618, 0.004);
  EXPECT_NEAR(dp, 0.11752, 0.02 * 0.11752);
}
