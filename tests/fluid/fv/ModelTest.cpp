// The "fv" fluid model as built from a case file: key checking, errors before the first step,
// and the stand-alone run's outputs.
#include "FvTestMeshes.hpp"

#include "common/Config.hpp"
#include "common/Error.hpp"
#include "fluid/fv/FvFluidModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

using namespace fsi::fluid;
using fsi::common::Config;

namespace {

std::string channelCase(const std::string& mesh, const std::string& extra = "") {
  return "[time]\ndt = 0.05\nend = 0.5\n[fluid]\nmodel = \"fv\"\nmesh = \"" + mesh +
         "\"\ndensity = 1.0\nviscosity = 0.01\nflow_rate_patch = \"left\"\nupstream_patch = \"left\"\n"
         "downstream_patch = \"right\"\n"
         "[fluid.patches.left]\ntype = \"velocity_inlet\"\nspeed = 1.0\n"
         "[fluid.patches.right]\ntype = \"pressure_outlet\"\npressure = 0.0\n"
         "[fluid.patches.bottom]\ntype = \"wall\"\n[fluid.patches.top]\ntype = \"symmetry\"\n"
         "[fluid.patches.back]\ntype = \"empty\"\n[fluid.patches.front]\ntype = \"empty\"\n"
         "[fluid.bodies.plate]\npatch = \"bottom\"\naxis_point = [0.0, 0.0, 0.0]\naxis_direction = [0.0, 0.0, 1.0]\n"
         "mesh_angle_deg = 0.0\n"
         "[fluid.probes.mid]\npoint = [1.0, 0.25, 0.05]\n" +
         extra;
}

/// The channel case with `keys` added to its [fluid] table.
std::string channelCaseWith(const std::string& keys) {
  std::string text = channelCase("mesh.msh");
  text.insert(text.find("model = \"fv\"\n") + 13, keys);
  return text;
}

std::string errorOf(const std::string& text, const std::filesystem::path& dir) {
  try {
    const Config c = Config::fromString(text, dir / "case.toml");
    makeFvFluidModel(c, {});
  } catch (const fsi::Error& e) {
    return e.what();
  }
  return "";
}

/// Runs the plate-at-rest channel case `text` (its mesh in `dir`) for `steps` windows of dt [s]
/// from t = 0 and returns the last window's result.
FluidResult runChannel(const std::string& text, const std::filesystem::path& dir, int steps, double dt) {
  const Config c = Config::fromString(text, dir / "case.toml");
  auto model = makeFvFluidModel(c, {});
  FluidResult r;
  for (int i = 0; i < steps; ++i) {
    model->saveState();
    r = model->advance(dt * i, dt, {{"plate", 0.0, 0.0, 0.0, false}});
    model->accept(dt * (i + 1));
  }
  return r;
}

/// A Courant-number blend key of [fluid] on the channel case (hexahedra, written to `dir`):
/// [5, 10] is taken; reversed, negative, one or three numbers are refused naming the key.
void expectCourantRangeChecks(const std::string& key, const std::filesystem::path& dir) {
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Hexahedra, 8, 4, 1, 2.0, 0.5, 0.1);
  EXPECT_EQ(errorOf(channelCaseWith(key + " = [5.0, 10.0]\n"), dir), "");
  const std::string reversed = errorOf(channelCaseWith(key + " = [10.0, 5.0]\n"), dir);
  EXPECT_NE(reversed.find(key), std::string::npos) << reversed;
  EXPECT_NE(reversed.find("two increasing Courant numbers"), std::string::npos) << reversed;
  for (const char* bad : {" = [-1.0, 5.0]\n", " = [5.0]\n", " = [1.0, 2.0, 3.0]\n"}) {
    const std::string e = errorOf(channelCaseWith(key + bad), dir);
    EXPECT_NE(e.find(key), std::string::npos) << key << bad << ": " << e;
  }
}

} // namespace

TEST(FvModel, CaseErrorsBeforeTheFirstStep) {
  const auto dir = fsi::fluid::fv::test::scratchDir("model_errors");
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Hexahedra, 8, 4, 1, 2.0, 0.5, 0.1);
  EXPECT_EQ(errorOf(channelCase("mesh.msh"), dir), "");
  EXPECT_NE(errorOf(channelCase("missing.msh"), dir).find("missing.msh"), std::string::npos);
  // a condition for a patch the mesh does not have
  EXPECT_NE(errorOf(channelCase("mesh.msh", "[fluid.patches.nowhere]\ntype = \"wall\"\n"), dir).find("nowhere"),
            std::string::npos);
  // a mesh patch without a condition
  std::string noTop = channelCase("mesh.msh");
  noTop.replace(noTop.find("[fluid.patches.top]\ntype = \"symmetry\"\n"), 38, "");
  EXPECT_NE(errorOf(noTop, dir).find("top"), std::string::npos) << errorOf(noTop, dir);
  // invalid values
  EXPECT_NE(errorOf(channelCase("mesh.msh", "").replace(0, 0, ""), dir), "x");
  std::string badType = channelCase("mesh.msh");
  badType.replace(badType.find("\"symmetry\""), 10, "\"slip\"");
  EXPECT_NE(errorOf(badType, dir).find("slip"), std::string::npos);
  std::string badRho = channelCase("mesh.msh");
  badRho.replace(badRho.find("density = 1.0"), 13, "density = -1.0");
  EXPECT_NE(errorOf(badRho, dir).find("density"), std::string::npos);
  // a Windkessel: on an outlet only, instead of a pressure, with all three elements
  const std::string rcr = "[fluid.patches.right.windkessel]\nproximal_resistance = 1.0\ncompliance = 0.1\n"
                          "distal_resistance = 10.0\n";
  std::string windkessel = channelCase("mesh.msh", rcr);
  windkessel.replace(windkessel.find("pressure = 0.0\n"), 15, "");
  EXPECT_EQ(errorOf(windkessel, dir), "");
  const std::string both = errorOf(channelCase("mesh.msh", rcr), dir);
  EXPECT_NE(both.find("[fluid.patches.right] pressure: the patch's pressure comes from its [patches.right.windkessel]"),
            std::string::npos) << both;
  std::string noCompliance = windkessel;
  noCompliance.replace(noCompliance.find("compliance = 0.1\n"), 17, "");
  const std::string missing = errorOf(noCompliance, dir);
  EXPECT_NE(missing.find("compliance"), std::string::npos) << missing;
  std::string onInlet = windkessel;
  const std::string velocityInlet = "type = \"velocity_inlet\"\nspeed = 1.0";
  onInlet.replace(onInlet.find(velocityInlet), velocityInlet.size(), "type = \"pressure_inlet\"\npressure = 1.0");
  onInlet.replace(onInlet.find("[fluid.patches.right.windkessel]"), 32, "[fluid.patches.left.windkessel]");
  const std::string inlet = errorOf(onInlet, dir);
  EXPECT_NE(inlet.find("a Windkessel needs type = \"pressure_outlet\""), std::string::npos) << inlet;
}

TEST(FvModel, StandaloneWritesOutputs) {
  const auto dir = fsi::fluid::fv::test::scratchDir("model_run");
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Hexahedra, 8, 4, 1, 2.0, 0.5, 0.1);
  const Config c = Config::fromString(channelCase("mesh.msh", "[fluid.output]\nvtk_interval = 5\n"), dir / "case.toml");
  const auto out = dir / "out";
  EXPECT_EQ(runFvStandalone(c, out), 0);
  for (const char* f : {"forces.csv", "probes.csv", "flow.csv", "vtk/fluid.pvd", "vtk/fluid_0.vtu", "vtk/fluid_1.vtu"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream forces(out / "forces.csv");
  std::string header, line;
  std::getline(forces, header);
  EXPECT_NE(header.find("bottom_Fvx"), std::string::npos);
  EXPECT_NE(header.find("plate_Maxis_p"), std::string::npos);
  int rows = 0;
  while (std::getline(forces, line)) ++rows;
  EXPECT_EQ(rows, 10);
  // the model interface: inflow through "left" = 1 m/s * 0.5 m * 0.1 m
  auto model = makeFvFluidModel(c, {});
  model->saveState();
  const FluidResult r1 = model->advance(0.0, 0.05, {{"plate", 0.0, 0.0, 0.0, false}});
  model->restoreState();
  const FluidResult r2 = model->advance(0.0, 0.05, {{"plate", 0.0, 0.0, 0.0, false}});
  EXPECT_NEAR(r1.flowRate, 0.05, 1e-12);
  ASSERT_EQ(r1.loads.size(), 1u);
  EXPECT_EQ(r1.loads[0].body, "plate");
  EXPECT_GT(r1.loads[0].force[0], 0.0); // wall shear drags the plate downstream
  EXPECT_DOUBLE_EQ(r1.loads[0].force[0], r2.loads[0].force[0]); // restoreState repeats the window exactly
  EXPECT_GT(r1.pressureDrop, 0.0);
  // a repeated window after BDF2 steps (three time levels) is bit-identical too
  model->accept(0.05);
  for (int i = 1; i < 4; ++i) {
    model->saveState();
    model->advance(0.05 * i, 0.05, {{"plate", 0.0, 0.0, 0.0, false}});
    model->accept(0.05 * (i + 1));
  }
  model->saveState();
  const FluidResult r3 = model->advance(0.2, 0.05, {{"plate", 0.0, 0.0, 0.0, false}});
  model->restoreState();
  const FluidResult r4 = model->advance(0.2, 0.05, {{"plate", 0.0, 0.0, 0.0, false}});
  ASSERT_EQ(r4.loads.size(), 1u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r3.loads[0].force[k], r4.loads[0].force[k]);
  EXPECT_EQ(r3.loads[0].momentPressure, r4.loads[0].momentPressure);
  EXPECT_EQ(r3.pressureDrop, r4.pressureDrop);
  EXPECT_NE(r3.loads[0].force[0], r1.loads[0].force[0]); // the flow did develop
  EXPECT_THROW(model->advance(0.25, 0.05, {{"flap", 0.0, 0.0, 0.0, false}}), fsi::Error);
}

namespace {

/// The hinged-plate channel on a coarse mesh, the plate's motion given by `motion` (keys of
/// [fluid.bodies.plate]), and `extra` sections.
std::string plateCase(const std::filesystem::path& mesh, const std::string& motion, const std::string& extra = "") {
  return "[time]\ndt = 1e-4\nend = 2e-3\n[fluid]\nmodel = \"fv\"\nmesh = \"" + mesh.string() +
         "\"\ndensity = 1060.0\nviscosity = 3.7e-3\n"
         "[fluid.patches.inlet]\ntype = \"velocity_inlet\"\nspeed = 0.05\n"
         "[fluid.patches.outlet]\ntype = \"pressure_outlet\"\n[fluid.patches.walls]\ntype = \"wall\"\n"
         "[fluid.patches.plate]\ntype = \"wall\"\n[fluid.patches.front]\ntype = \"empty\"\n"
         "[fluid.patches.back]\ntype = \"empty\"\n"
         "[fluid.bodies.plate]\npatch = \"plate\"\naxis_point = [0.0, 0.0, 0.0]\naxis_direction = [0.0, 0.0, -1.0]\n"
         "mesh_angle_deg = 30.0\n" +
         motion + extra;
}

std::filesystem::path coarsePlate(const std::string& name) {
  return fsi::fluid::fv::test::makePlateMesh(fsi::fluid::fv::test::scratchDir(name),
                                             {{"h_plate", 0.6e-3}, {"h_far", 3e-3}});
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string standaloneError(const std::string& text, const std::filesystem::path& out, const BodyStops& stops = {}) {
  try {
    runFvStandalone(Config::fromString(text, out.parent_path() / "case.toml"), out, stops);
  } catch (const fsi::Error& e) {
    return e.what();
  }
  return "";
}

int dataRows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  int rows = -1;
  while (std::getline(in, line)) ++rows;
  return rows;
}

} // namespace

// A prescribed harmonic motion runs stand-alone; the moment follows the plate. The plate turns
// from 30 to 35 deg: a VTK snapshot as it passes 32 and 34 deg (not 40), and the last one; the
// pressure difference at its tip is written every step.
TEST(FvModel, PrescribedMotionStandalone) {
  const auto mesh = coarsePlate("model_prescribed");
  const auto out = mesh.parent_path() / "out";
  const std::string outputs = "[fluid.output]\nvtk_angles_deg = [32.0, 34.0, 40.0]\n"
                              "[fluid.bodies.plate.pressure_difference.tip]\npoint = [4e-3, 6.9282e-3, 0.5e-3]\n"
                              "outer_normal = [0.866025, -0.5, 0.0]\nradius = 0.8e-3\n";
  EXPECT_EQ(standaloneError(plateCase(mesh, "amplitude_deg = 5.0\nfrequency = 125.0\n", outputs), out), "");
  EXPECT_EQ(dataRows(out / "forces.csv"), 20);
  EXPECT_EQ(dataRows(out / "pressure_difference.csv"), 20);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::filesystem::exists(out / "vtk" / ("fluid_" + std::to_string(i) + ".vtu")));
  EXPECT_FALSE(std::filesystem::exists(out / "vtk" / "fluid_3.vtu"));
  std::ifstream in(out / "pressure_difference.csv");
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "time,plate_tip_dp");
  while (std::getline(in, row)) EXPECT_EQ(row.find("nan"), std::string::npos) << row;
}

// Bad motion input is refused before the first step, naming the key and what is accepted.
TEST(FvModel, BadMotionInputIsRefused) {
  const auto mesh = coarsePlate("model_bad_motion");
  const auto out = mesh.parent_path() / "out";
  // outside the structure's stops
  const std::string stops = standaloneError(plateCase(mesh, "amplitude_deg = 20.0\nfrequency = 50.0\n"), out,
                                            {{"plate", {0.0, 40.0 * 3.14159265358979 / 180.0}}});
  EXPECT_TRUE(contains(stops, "plate: the prescribed angle runs from 10 to 50 deg, outside the stops")) << stops;
  // the case with `from` replaced by `to`: its error
  const auto errorWith = [&](const std::string& from, const std::string& to) {
    std::string text = plateCase(mesh, "");
    text.replace(text.find(from), from.size(), to);
    return standaloneError(text, out);
  };
  const std::string axis = "axis_direction = [0.0, 0.0, -1.0]";
  // a zero hinge axis
  const std::string zero = errorWith(axis, "axis_direction = [0.0, 0.0, 0.0]");
  EXPECT_TRUE(contains(zero, "axis_direction")) << zero;
  // an axis that would take the plate out of the slab
  const std::string tilted = errorWith(axis, "axis_direction = [0.0, 1.0, -1.0]");
  EXPECT_TRUE(contains(tilted, "not normal to the plane")) << tilted;
  // a body on a patch that is not a wall
  const std::string inlet = errorWith("patch = \"plate\"", "patch = \"inlet\"");
  EXPECT_TRUE(contains(inlet, "must be a wall")) << inlet;
  // sliding nodes on the body's own wall
  const std::string bodySlides =
      errorWith("[fluid.patches.plate]\ntype = \"wall\"\n", "[fluid.patches.plate]\ntype = \"wall\"\nmesh_slides_within = 1e-3\n");
  EXPECT_TRUE(contains(bodySlides, "[fluid.patches.plate] mesh_slides_within")) << bodySlides;
  EXPECT_TRUE(contains(bodySlides, "turn with the body")) << bodySlides;
  // a surface-of-revolution axis given by half, or without sliding nodes
  const std::string halfAxis =
      errorWith("[fluid.patches.plate]\ntype = \"wall\"\n", "[fluid.patches.plate]\ntype = \"wall\"\nmesh_slide_axis_point = [0.0, 0.0, 0.0]\n");
  EXPECT_TRUE(contains(halfAxis, "give both mesh_slide_axis_point and mesh_slide_axis_direction")) << halfAxis;
  const std::string axisOnly = errorWith("[fluid.patches.plate]\ntype = \"wall\"\n",
                                         "[fluid.patches.plate]\ntype = \"wall\"\nmesh_slide_axis_point = [0.0, 0.0, 0.0]\n"
                                         "mesh_slide_axis_direction = [1.0, 0.0, 0.0]\n");
  EXPECT_TRUE(contains(axisOnly, "mesh_slide_axis_point: the wall's nodes slide only with mesh_slides_within > 0"))
      << axisOnly;
  // the mesh's angle missing while the mesh moves
  const std::string noAngle = errorWith("mesh_angle_deg = 30.0\n", "");
  EXPECT_TRUE(contains(noAngle, "mesh_angle_deg")) << noAngle;
}

// A motion the mesh cannot follow stops the run naming the step, the cell's position and the
// angle; the rows written before are kept.
TEST(FvModel, MotionThatInvertsACellStopsTheRun) {
  const auto mesh = coarsePlate("model_inverting");
  const auto dir = mesh.parent_path();
  std::ofstream(dir / "angle.csv") << "time, angle\n0, 30\n2e-3, -60\n";
  const std::string e = standaloneError(plateCase(mesh, "angle_table = \"angle.csv\"\n"), dir / "out");
  EXPECT_NE(e.find("inverts cell"), std::string::npos) << e;
  EXPECT_NE(e.find("in step "), std::string::npos) << e;
  EXPECT_NE(e.find("plate "), std::string::npos) << e;
  EXPECT_NE(e.find("near ("), std::string::npos) << e;
  EXPECT_GT(dataRows(dir / "out" / "forces.csv"), 0);
}

// In a coupled run a motion the mesh cannot follow is refused, not fatal: the answer says why,
// and the window repeated from its saved state is bit-identical to one that never saw it.
TEST(FvModel, CoupledModelRefusesAMotionItCannotFollow) {
  const auto mesh = coarsePlate("model_refusing");
  const Config c = Config::fromString(plateCase(mesh, ""), mesh.parent_path() / "case.toml");
  const double deg = 3.14159265358979 / 180.0;
  const std::vector<fsi::transport::BodyKinematics> fine{{"plate", 30.5 * deg, 100.0, 0.0, false}};
  auto model = makeFvFluidModel(c, {});
  model->saveState();
  const FluidResult taken = model->advance(0.0, 1e-4, fine);
  EXPECT_TRUE(taken.rejected.empty()) << taken.rejected;
  model->restoreState();
  const FluidResult refused = model->advance(0.0, 1e-4, {{"plate", -60.0 * deg, 0.0, 0.0, false}});
  EXPECT_TRUE(contains(refused.rejected, "inverts cell") && contains(refused.rejected, "plate -60 deg"))
      << refused.rejected;
  ASSERT_EQ(refused.loads.size(), 1u);
  EXPECT_EQ(refused.loads[0].body, "plate");
  EXPECT_EQ(refused.loads[0].momentPressure, 0.0);
  model->restoreState();
  const FluidResult again = model->advance(0.0, 1e-4, fine);
  EXPECT_EQ(again.loads[0].momentPressure, taken.loads[0].momentPressure);
  EXPECT_EQ(again.loads[0].momentViscous, taken.loads[0].momentViscous);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(again.loads[0].force[k], taken.loads[0].force[k]);
  EXPECT_EQ(again.pressureDrop, taken.pressureDrop);
}

namespace {

/// The plate case meshed from a copy of the hinged-plate geometry script in `dir` (`tail`
/// appended to the script), remeshing with the `[fluid.remesh]` keys `limits`.
std::string remeshCase(const std::filesystem::path& dir, const std::string& angleParameter, const std::string& motion,
                       const std::string& limits, const std::string& tail = "") {
  const auto geo = dir / "plate.geo";
  std::filesystem::copy_file(std::filesystem::path(FSI_FV_CASES_DIR) / "fsi_hinged_plate" / "plate.geo", geo,
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(geo, std::ios::app) << tail;
  return plateCase(geo, "angle_parameter = \"" + angleParameter + "\"\n" + motion,
                   "[fluid.mesh_parameters]\nh_plate = 0.6e-3\nh_far = 3e-3\n[fluid.remesh]\n" + limits);
}

} // namespace

// Remeshing errors name the geometry script and the bodies' angles (and gmsh's message when the
// script fails); the rows written before a failing remesh are kept.
TEST(FvModel, RemeshingErrorsNameTheScriptAndTheAngles) {
  const auto dir = fsi::fluid::fv::test::scratchDir("model_remesh_errors");
  const auto out = dir / "out";
  const std::string motion = "angle_table = \"angle.csv\"\n";
  std::ofstream(dir / "angle.csv") << "time, angle\n0, 30\n2e-3, 60\n";
  // a script that does not take the angle parameter: refused before the first step
  const std::string unknown = standaloneError(remeshCase(dir, "tilt", motion, "enabled = true\n"), out);
  EXPECT_TRUE(contains(unknown, "plate.geo") && contains(unknown, "defines no parameter 'tilt'")) << unknown;
  EXPECT_FALSE(std::filesystem::exists(out / "forces.csv"));
  // a script that fails away from 30 deg: the remesh fails naming the script and the angle
  const std::string fails = standaloneError(
      remeshCase(dir, "angle_deg", motion, "enabled = true\nmin_volume_ratio = 0.8\n",
                 "If (Abs(angle_deg - 30) > 1e-6)\n  Error(\"no mesh at this angle\");\n  Mesh.NoSuchOption = 1;\nEndIf\n"),
      out);
  EXPECT_TRUE(contains(fails, "remeshing from") && contains(fails, "plate.geo") && contains(fails, "with plate 42 deg failed"))
      << fails;
  EXPECT_TRUE(contains(fails, "no mesh at this angle")) << fails; // gmsh's own message
  EXPECT_GT(dataRows(out / "forces.csv"), 0);
  // limits a new mesh cannot meet: one clear error naming the script, the angles and the limits
  const std::string strict =
      standaloneError(remeshCase(dir, "angle_deg", motion, "enabled = true\nmin_volume_ratio = 0.99999\n"), out);
  EXPECT_TRUE(contains(strict, "plate.geo") && contains(strict, "plate 30 deg") && contains(strict, "min_volume_ratio"))
      << strict;
}

// With remeshing, a motion that even the mesh made anew cannot take is refused; the window's
// repeats then start from that new mesh, which takes a smaller motion.
TEST(FvModel, CoupledModelRefusesAMotionTheNewMeshCannotTakeEither) {
  const auto dir = fsi::fluid::fv::test::scratchDir("model_refusing_remesh");
  const Config c = Config::fromString(remeshCase(dir, "angle_deg", "", "enabled = true\nmin_volume_ratio = 0.9\n"),
                                      dir / "case.toml");
  const double deg = 3.14159265358979 / 180.0;
  auto model = makeFvFluidModel(c, dir / "out");
  model->saveState();
  const FluidResult refused = model->advance(0.0, 1e-4, {{"plate", 45.0 * deg, 0.0, 0.0, false}});
  EXPECT_TRUE(contains(refused.rejected, "still beyond the [fluid.remesh] limits") &&
              contains(refused.rejected, "plate 30 deg"))
      << refused.rejected;
  model->restoreState();
  const FluidResult taken = model->advance(0.0, 1e-4, {{"plate", 30.01 * deg, 1.0, 0.0, false}});
  EXPECT_TRUE(taken.rejected.empty()) << taken.rejected;
  model.reset(); // closes its files
  EXPECT_EQ(dataRows(dir / "out" / "remesh.csv"), 1); // the window's repeat used the mesh made anew, not another
  EXPECT_TRUE(std::isfinite(taken.loads.at(0).momentPressure));
  EXPECT_NE(taken.loads.at(0).momentPressure, 0.0);
}

TEST(FvModel, RhieChowCarryCourantIsTwoIncreasingNumbers) {
  const auto dir = fsi::fluid::fv::test::scratchDir("model_carry");
  expectCourantRangeChecks("rhie_chow_carry_courant", dir);
  EXPECT_EQ(errorOf(channelCaseWith("convection = \"upwind\"\nrhie_chow_carry_courant = [5.0, 10.0]\n"), dir), "");
}

TEST(FvModel, RhieChowCarryCourantActsOnlyAboveItsFrom) {
  // Developing channel flow on tetrahedra, Courant numbers up to 10.5: a blend from Courant 50
  // leaves every step bit for bit as without the key; a blend that ends below the flow's Courant
  // numbers takes the carried-over Rhie-Chow flux out everywhere and changes the loads.
  const auto dir = fsi::fluid::fv::test::scratchDir("model_carry_run");
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Tetrahedra, 8, 4, 1, 2.0, 0.5, 0.1);
  auto run = [&](const std::string& keys) { return runChannel(channelCaseWith(keys), dir, 6, 0.05); };
  const FluidResult plain = run("");
  const FluidResult above = run("rhie_chow_carry_courant = [50.0, 100.0]\n");
  const FluidResult everywhere = run("rhie_chow_carry_courant = [0.0, 1e-9]\n");
  ASSERT_EQ(plain.loads.size(), 1u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(above.loads[0].force[k], plain.loads[0].force[k]);
  EXPECT_EQ(above.pressureDrop, plain.pressureDrop);
  EXPECT_NE(everywhere.pressureDrop, plain.pressureDrop);
  EXPECT_NE(everywhere.loads[0].force[1], plain.loads[0].force[1]);
}

TEST(FvModel, ConvectionUpwindCourantIsTwoIncreasingNumbersForAHigherOrderScheme) {
  const auto dir = fsi::fluid::fv::test::scratchDir("model_blend");
  expectCourantRangeChecks("convection_upwind_courant", dir);
  const std::string upwind =
      errorOf(channelCaseWith("convection = \"upwind\"\nconvection_upwind_courant = [1.0, 2.0]\n"), dir);
  EXPECT_NE(upwind.find("convection = \"upwind\""), std::string::npos) << upwind;
}

TEST(FvModel, ConvectingFluxIsExtrapolatedOrOld) {
  const auto dir = fsi::fluid::fv::test::scratchDir("model_convecting");
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Hexahedra, 8, 4, 1, 2.0, 0.5, 0.1);
  for (const char* ok : {"extrapolated", "old"})
    EXPECT_EQ(errorOf(channelCaseWith(std::string("convecting_flux = \"") + ok + "\"\n"), dir), "") << ok;
  const std::string bad = errorOf(channelCaseWith("convecting_flux = \"newest\"\n"), dir);
  EXPECT_NE(bad.find("convecting_flux"), std::string::npos) << bad;
  EXPECT_NE(bad.find("extrapolated"), std::string::npos) << bad;
}

TEST(FvModel, OldConvectingFluxDiffersAtFirstOrderInTheStep) {
  // Channel flow on tetrahedra, started uniform at the inlet speed, to t = 0.3 s: convecting with
  // phi^n instead of 2 phi^n - phi^{n-1} changes the BDF2 pressure drop and drag by O(dt) (the
  // differences halve with the step); with implicit Euler both are phi^n, bit for bit.
  const auto dir = fsi::fluid::fv::test::scratchDir("model_convecting_run");
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Tetrahedra, 8, 4, 1, 2.0, 0.5, 0.1);
  auto run = [&](const std::string& keys, int steps) {
    return runChannel(channelCaseWith("initial_velocity = [1.0, 0.0, 0.0]\n" + keys), dir, steps, 0.3 / steps);
  };
  std::vector<double> dpDiff, dragDiff;
  for (int steps : {12, 24, 48}) {
    const FluidResult extrapolated = run("", steps);
    const FluidResult old = run("convecting_flux = \"old\"\n", steps);
    dpDiff.push_back(std::abs(old.pressureDrop - extrapolated.pressureDrop));
    dragDiff.push_back(std::abs(old.loads[0].force[0] - extrapolated.loads[0].force[0]));
  }
  for (const auto* diff : {&dpDiff, &dragDiff})
    for (std::size_t k = 1; k < diff->size(); ++k) {
      const double ratio = (*diff)[k - 1] / (*diff)[k];
      EXPECT_GT(ratio, 1.7) << "difference " << (*diff)[k - 1] << " -> " << (*diff)[k];
      EXPECT_LT(ratio, 2.7) << "difference " << (*diff)[k - 1] << " -> " << (*diff)[k];
    }
  const FluidResult eulerExtrapolated = run("time_scheme = \"euler\"\n", 6);
  const FluidResult eulerOld = run("time_scheme = \"euler\"\nconvecting_flux = \"old\"\n", 6);
  EXPECT_EQ(eulerOld.pressureDrop, eulerExtrapolated.pressureDrop);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(eulerOld.loads[0].force[k], eulerExtrapolated.loads[0].force[k]);
}
