// Remeshing: a plate in a channel (2-D slab, and a 3-D duct) turned through 60 degrees and back,
// its tip passing 0.07 mm from the wall at 24 degrees: no inverted cell, the fluid volume
// conserved between remeshes, divergence-free face fluxes after every remesh, a continuous
// moment, and a window repeated across a remesh bit for bit.
#include "FvTestMeshes.hpp"

#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/MeshLoader.hpp"
#include "fluid/fv/post/Loads.hpp"
#include "fluid/fv/remesh/Remesher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <numbers>

using namespace fsi::fluid::fv;

namespace {

constexpr double pi = std::numbers::pi, degree = pi / 180.0;
// the plate (chord 8 mm, 0.4 mm thick) hinged so that at 24 deg its tip corner is 0.07 mm from
// the channel's top wall (y = 10 mm)
constexpr double chord = 8e-3, thickness = 0.4e-3, gap = 0.07e-3;
const double hingeY = 10e-3 - gap - chord * std::cos(24 * degree) - 0.5 * thickness * std::sin(24 * degree);

GeometryParameters plateParameters(double hPlate, double hTip, double hFar) {
  return {{"hinge_y", hingeY}, {"h_plate", hPlate}, {"h_tip", hTip}, {"h_far", hFar}};
}

/// The 3-D duct `depth` deep [m], the plate `depth` - 2 mm wide across its middle, 1.5 and 3 times
/// `depth` upstream and downstream of the hinge.
GeometryParameters plate3dParameters(double hPlate, double hTip, double hFar, double depth) {
  GeometryParameters p = plateParameters(hPlate, hTip, hFar);
  p.insert({{"span", depth}, {"width", depth - 2e-3}, {"upstream", 1.5 * depth}, {"downstream", 3 * depth},
            {"tip_zone", 4e-3}});
  return p;
}

/// Remeshing on, with the [fluid.remesh] defaults (the limits of a tetrahedral mesh).
RemeshSpec defaultLimits() {
  RemeshSpec limits;
  limits.enabled = true;
  return limits;
}

/// The slab's limits: its prisms stay sound to 80 deg of non-orthogonality.
RemeshSpec slabLimits() { return RemeshSpec{true, 80.0, 6.0, 0.1}; }

std::filesystem::path plateGeo() { return std::filesystem::path(FSI_FV_CASES_DIR) / "fsi_hinged_plate" / "plate.geo"; }

/// Solver and remesher on the plate channel, the plate at `angleDeg` in the mesh.
struct PlateRun {
  std::unique_ptr<FvSolver> solver;
  std::unique_ptr<Remesher> remesher;
  BodySpec plate;

  /// `slide`: mesh_slides_within of the channel's walls and of the duct's side walls [m].
  PlateRun(const GeometryParameters& fixed, double angleDeg, const std::string& pressureSolver = "cholmod",
           const RemeshSpec& limits = slabLimits(), std::pair<double, double> slide = {0.0, 0.0}) {
    plate.name = "plate";
    plate.patch = "plate";
    plate.axis.point = Vec3(0, hingeY, 0);
    plate.axis.direction = Vec3(0, 0, -1);
    plate.meshAngle = angleDeg * degree;
    plate.angleParameter = "angle_deg";
    FvSettings s;
    s.density = 1060.0;
    s.viscosity = 3.7e-3;
    PatchSpec inlet, outlet, sides; // the sides are empty planes of the slab, or the duct's walls
    inlet.type = PatchType::VelocityInlet;
    inlet.speed = 0.05;
    outlet.type = PatchType::PressureOutlet;
    const auto width = fixed.find("width");
    if (width == fixed.end() || width->second <= 0.0) sides.type = PatchType::Empty;
    PatchSpec walls;
    walls.meshSlideWithin = slide.first;
    if (sides.type == PatchType::Wall) sides.meshSlideWithin = slide.second;
    s.patches = {{"inlet", inlet}, {"outlet", outlet}, {"walls", walls}, {"plate", {}}, {"front", sides}, {"back", sides}};
    s.bodies = {plate};
    s.motion.method = "smoothing";
    s.pressureSolver = pressureSolver;
    if (const char* g = std::getenv("FV_REMESH_GRADIENT")) { // the benchmark's choice; the suite keeps the default
      const std::string choice = g;
      if (choice == "gauss") s.gradient = GradientScheme::Gauss;
      else if (choice == "corrected_gauss") s.skewnessGradient = SkewnessGradient::CorrectedGauss;
      else if (choice != "least_squares")
        ADD_FAILURE() << "FV_REMESH_GRADIENT = " << choice << ": accepted gauss, corrected_gauss, least_squares";
    }
    s.initialVelocity = Vec3(inlet.speed, 0, 0); // no impulsive start
    const auto file = plateGeo();
    auto make = [file](const GeometryParameters& p) { return std::make_unique<Mesh>(loadMesh(file, p)); };
    remesher = std::make_unique<Remesher>(limits, file.string(), fixed, std::vector<BodySpec>{plate}, make);
    solver = std::make_unique<FvSolver>(make(remesher->parametersAt({plate.meshAngle})), s);
  }
  double moment() const {
    const PatchLoads l = patchLoads(*solver, "plate", plate.axis.point, plate.axis.direction);
    return l.axisMomentPressure + l.axisMomentViscous;
  }
  double volume() const {
    double v = 0.0;
    for (double c : solver->mesh().cellVolumes()) v += c;
    return v;
  }
};

/// theta(t) = 54 - 30 cos(2 pi t / period) [deg] and its rate.
BodyState opening(double t, double period) {
  const double w = 2 * pi / period;
  return {(54.0 - 30.0 * std::cos(w * t)) * degree, 30.0 * degree * w * std::sin(w * t)};
}

/// What a turn 24 -> 84 -> 24 deg shows.
struct Rotation {
  int steps = 0, cells = 0;
  std::size_t remeshes = 0;
  double worstVolume = 0.0;     ///< fluid volume change between remeshes, relative
  double worstDivergence = 0.0; ///< after the projections
  double range = 0.0;           ///< of the moment [N m]
  double worstJump = 0.0;       ///< largest moment change of a step across a remesh [N m]
  double worstStep = 0.0;       ///< of another step [N m]
  double meshing = 0.0, transfer = 0.0, projection = 0.0; ///< [s]
  bool converged = true;
};

/// Turns the plate through theta(t) = 54 - 30 cos(2 pi t / period) over one period in steps dt.
Rotation turnThroughSixty(PlateRun& run, double period, double dt) {
  Rotation r;
  r.steps = static_cast<int>(std::lround(period / dt));
  std::vector<double> moments;
  double volume = run.volume();
  const bool trace = std::getenv("FV_REMESH_TRACE") != nullptr; // a line per step
  for (int i = 1; i <= r.steps; ++i) {
    const double t1 = i * dt;
    run.remesher->move(*run.solver, {opening(t1, period)}, dt);
    const StepReport rep = run.solver->step(dt);
    r.converged = rep.converged && r.converged;
    if (trace) {
      Eigen::Index worst = 0;
      const double umax = run.solver->velocity().rowwise().norm().maxCoeff(&worst);
      const Vec3 at = run.solver->mesh().cellCentres()[worst];
      std::printf("step %d t %.5f theta %.2f Co %.3f div %.2e momentum %d %.1e pressure %d %.1e |u| %.3e at (%.3f %.3f "
                  "%.3f) mm V %.2e M %.4e\n",
                  i, t1, opening(t1, period).angle / degree, rep.courant, rep.continuityError, rep.momentum.iterations,
                  rep.momentum.finalResidual, rep.pressure.iterations, rep.pressure.finalResidual, umax, 1e3 * at.x(),
                  1e3 * at.y(), 1e3 * at.z(), run.solver->mesh().cellVolumes()[worst], run.moment());
      std::fflush(stdout);
    }
    const bool remeshed = run.remesher->records().size() > r.remeshes;
    if (remeshed) { // a new mesh: its volume is the reference
      r.remeshes = run.remesher->records().size();
      r.worstDivergence = std::max(r.worstDivergence, run.remesher->records().back().report.divergenceAfter);
      volume = run.volume();
    }
    if (i > 5) { // after the start-up transient of the flow
      const double change = std::abs(run.moment() - moments.back());
      double& worst = remeshed ? r.worstJump : r.worstStep;
      worst = std::max(worst, change);
    }
    r.worstVolume = std::max(r.worstVolume, std::abs(run.volume() - volume) / volume);
    moments.push_back(run.moment());
  }
  const auto [lo, hi] = std::minmax_element(moments.begin() + 5, moments.end());
  r.range = *hi - *lo;
  for (const auto& rec : run.remesher->records()) {
    r.meshing += rec.meshSeconds;
    r.transfer += rec.transferSeconds;
    r.projection += rec.projectionSeconds;
  }
  r.cells = run.solver->mesh().nCells();
  return r;
}

void print(const char* what, const PlateRun& run, const Rotation& r) {
  const FvTimings& tm = run.solver->timings();
  const double total = tm.motion + tm.geometry + r.meshing + r.transfer + tm.flow;
  std::printf("%s, plate 24 -> 84 -> 24 deg past a 0.07 mm gap: %zu remeshes, %d steps, %d cells at the end; fluid "
              "volume between remeshes to %.1e; divergence after the projections at most %.1e; moment range %.3e N m, "
              "largest change of a step across a remesh %.2f of the range, of another step %.2f; wall time %.1f s: "
              "motion %.0f %%, geometry and set-up %.0f %% (projections %.2f s), meshing %.0f %%, transfer %.1f %%, "
              "flow %.0f %%\n",
              what, r.remeshes, r.steps, r.cells, r.worstVolume, r.worstDivergence, r.range, r.worstJump / r.range,
              r.worstStep / r.range, total, 100 * tm.motion / total, 100 * tm.geometry / total, r.projection,
              100 * r.meshing / total, 100 * r.transfer / total, 100 * tm.flow / total);
}

void expectSound(const Rotation& r) {
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.remeshes, 2u);
  EXPECT_LT(r.worstVolume, 1e-12);
  EXPECT_LT(r.worstDivergence, 1e-9); // the projection to a relative residual of 1e-12
  EXPECT_LT(r.worstJump, 2.0 * r.worstStep); // no jump beyond what the motion itself brings from step to step
}

/// h_plate, h_tip, h_far [m] from FV_REMESH_H ("h_plate h_tip h_far"), or from `fallback`.
std::array<double, 3> meshSizes(const char* fallback) {
  const char* h = std::getenv("FV_REMESH_H");
  std::istringstream in(h ? h : fallback);
  std::array<double, 3> sizes{};
  in >> sizes[0] >> sizes[1] >> sizes[2];
  return sizes;
}

} // namespace

TEST(FvRemesh, PlateTurnsThroughSixtyDegreesPastAGap) {
  PlateRun run(plateParameters(0.4e-3, 0.035e-3, 2.5e-3), 24.0);
  const Rotation r = turnThroughSixty(run, 0.04, 2e-4);
  print("2-D slab", run, r);
  expectSound(r);
}

// The duct's walls slide near the plate: the channel's top and bottom within 4 mm, the side walls
// (parallel to the plate's turn, 1 mm from its edges) wherever the smoothing takes them.
TEST(FvRemesh, PlateTurnsThroughSixtyDegreesPastAGapIn3D) {
  PlateRun run(plate3dParameters(1e-3, 0.1e-3, 3e-3, 6e-3), 24.0, "cholmod", defaultLimits(), {4e-3, 1.0});
  const Rotation r = turnThroughSixty(run, 0.04, 2e-4);
  print("3-D duct", run, r);
  expectSound(r);
}

/// The fine versions (scripts/bench fv-remesh): FV_REMESH_CASE "2d" or "3d", FV_REMESH_H
/// "h_plate h_tip h_far" [m], FV_REMESH_DT [s] for a period of 0.04 s, FV_REMESH_DEPTH the 3-D duct's [m],
/// FV_REMESH_PRESSURE the pressure solver (cholmod); FV_REMESH_SLIDE "walls sides" the walls'
/// mesh_slides_within [m] (0 0: held); FV_REMESH_GRADIENT "gauss" for Gauss cell gradients,
/// "corrected_gauss" for least squares with skewness_gradient = "corrected_gauss", or
/// "least_squares" (the default); FV_REMESH_TRACE set prints a line per step (Courant number, solver
/// iterations, the largest velocity and where it is, the moment).
TEST(FvRemesh, DISABLED_RotationBenchmark) {
  const char* kind = std::getenv("FV_REMESH_CASE");
  const bool threeD = kind && std::string(kind) == "3d";
  const auto [hPlate, hTip, hFar] = meshSizes("0.2e-3 0.035e-3 1.5e-3");
  const char* dt = std::getenv("FV_REMESH_DT");
  const char* depth = std::getenv("FV_REMESH_DEPTH");
  const char* pressure = std::getenv("FV_REMESH_PRESSURE");
  std::pair<double, double> slide{0.0, 0.0};
  if (const char* s = std::getenv("FV_REMESH_SLIDE")) std::istringstream(s) >> slide.first >> slide.second;
  PlateRun run(threeD ? plate3dParameters(hPlate, hTip, hFar, depth ? std::stod(depth) : 10e-3)
                      : plateParameters(hPlate, hTip, hFar),
               24.0, pressure ? pressure : "cholmod",
               threeD ? defaultLimits() : slabLimits(), slide);
  const Rotation r = turnThroughSixty(run, 0.04, dt ? std::stod(dt) : 1e-4);
  print(threeD ? "3-D duct" : "2-D slab", run, r);
  expectSound(r);
}

// A window repeated across a remesh: the state saved before it is restored exactly (the old mesh
// and its fields), and the repeat reproduces the first solve bit for bit.
TEST(FvRemesh, RepeatedWindowAcrossARemeshIsBitIdentical) {
  struct Variant {
    std::string kind; // pressure solver
    GeometryParameters geometry;
    double maxNonOrthogonality; // low enough for a remesh within a few windows
  };
  const std::vector<Variant> variants = {{"cholmod", plateParameters(0.4e-3, 0.1e-3, 2.5e-3), 55.0},
                                         {"amg", plateParameters(0.4e-3, 0.1e-3, 2.5e-3), 55.0},
                                         {"amg", plate3dParameters(1e-3, 0.2e-3, 3e-3, 6e-3), 80.0}};
  for (const auto& [kind, geometry, limit] : variants) {
    PlateRun run(geometry, 60.0, kind, RemeshSpec{true, limit, 6.0, 0.1});
    const double dt = 2e-4, step = 2.0 * degree;
    // turn by 2 deg a window until a window has to remesh; that window is solved twice
    FvSolver::State saved;
    std::vector<Vec3> pointsBefore;
    VectorField uBefore;
    BodyState next;
    for (int i = 1; run.remesher->records().empty(); ++i) {
      ASSERT_LT(i, 40) << kind << ": no remesh";
      saved = run.solver->saveState();
      pointsBefore = run.solver->mesh().points();
      uBefore = run.solver->velocity();
      next = {60.0 * degree + i * step, step / dt};
      run.remesher->move(*run.solver, {next}, dt);
      if (run.remesher->records().empty()) run.solver->step(dt);
    }
    const BodyState far = next;
    run.solver->step(dt);
    const VectorField u1 = run.solver->velocity();
    const Eigen::VectorXd p1 = run.solver->pressure(), phi1 = run.solver->faceFlux();
    const std::vector<Vec3> points1 = run.solver->mesh().points();
    run.solver->restoreState(saved);
    EXPECT_EQ(run.solver->mesh().points(), pointsBefore) << kind;
    EXPECT_TRUE(run.solver->velocity() == uBefore) << kind;
    run.remesher->move(*run.solver, {far}, dt);
    run.solver->step(dt);
    EXPECT_EQ(run.solver->mesh().points(), points1) << kind;
    EXPECT_TRUE(run.solver->velocity() == u1) << kind;
    EXPECT_TRUE(run.solver->pressure() == p1) << kind;
    EXPECT_TRUE(run.solver->faceFlux() == phi1) << kind;
  }
}

/// The cost of one remesh of the 3-D duct (scripts/bench fv-remesh): FV_REMESH_H "h_plate h_tip
/// h_far" [m] (default about 280k cells), the plate at 30 deg after a few steps of flow.
TEST(FvRemesh, DISABLED_FullRemeshTiming) {
  const auto [hPlate, hTip, hFar] = meshSizes("0.25e-3 0.07e-3 0.9e-3");
  PlateRun run(plate3dParameters(hPlate, hTip, hFar, 10e-3), 30.0, "auto", defaultLimits());
  const double dt = 1e-4, rate = 0.1 * degree / dt;
  for (int i = 1; i <= 3; ++i) {
    run.remesher->move(*run.solver, {{(30.0 + 0.1 * i) * degree, rate}}, dt);
    run.solver->step(dt);
  }
  const RemeshRecord r = run.remesher->remesh(*run.solver, dt);
  const auto t0 = std::chrono::steady_clock::now();
  const MotionQuality q = run.solver->moveBodies({{30.4 * degree, rate}}, nullptr);
  const double motion = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const StepReport rep = run.solver->step(dt);
  std::printf("3-D remesh at 30.3 deg: %d -> %d cells, %.2f s meshing (fsi-mesh), %.2f s transfer, %.2f s set-up "
              "and projection (divergence %.1e -> %.1e), %.2f s the first motion on the new mesh (smoothing set-up); "
              "total %.2f s\n",
              r.cellsBefore, r.cellsAfter, r.meshSeconds, r.transferSeconds, r.projectionSeconds,
              r.report.divergenceBefore, r.report.divergenceAfter, motion,
              r.meshSeconds + r.transferSeconds + r.projectionSeconds + motion);
  EXPECT_LT(q.invertedCell, 0);
  EXPECT_TRUE(rep.converged);
  EXPECT_LT(r.report.divergenceAfter, 1e-10);
}

// A coupling iterate may carry a leaflet slightly past its stop: the remesh then makes the valve
// geometry (which refuses angles beyond its stops) at the stop, once the remesher has the limits.
TEST(FvRemesh, AngleLimitsKeepTheGeometryWithinTheStops) {
  const auto script = std::filesystem::path(FSI_FV_CASES_DIR) / "sjm27_2d" / "valve2d.geo";
  std::vector<BodySpec> bodies(2);
  bodies[0].name = "left";
  bodies[0].angleParameter = "angle_left_deg";
  bodies[1].name = "right";
  bodies[1].angleParameter = "angle_right_deg";
  Remesher remesher(defaultLimits(), script.string(), {{"mesh_level", 0.0}}, bodies,
                    [&](const GeometryParameters& p) { return std::make_unique<Mesh>(loadMesh(script, p)); });
  const std::vector<double> past{84.0107 * degree, 83.99 * degree};
  try {
    remesher.meshAt(past);
    FAIL() << "the geometry accepted 84.0107 deg";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("outside the stops"), std::string::npos) << e.what();
  }
  remesher.setAngleLimits({{24 * degree, 84 * degree}, {24 * degree, 84 * degree}});
  const auto p = remesher.parametersAt(past);
  EXPECT_DOUBLE_EQ(p.at("angle_left_deg"), 84.0);
  EXPECT_NEAR(p.at("angle_right_deg"), 83.99, 1e-12);
  EXPECT_GT(remesher.meshAt(past)->nCells(), 1000);
  // a remesh with the body past the limit: the new mesh is made, and recorded, at the limit
  PlateRun run(plateParameters(0.6e-3, 0.6e-3, 3e-3), 40.0);
  run.remesher->setAngleLimits({{24 * degree, 39.5 * degree}});
  const RemeshRecord r = run.remesher->remesh(*run.solver, 1e-4);
  ASSERT_EQ(r.angles.size(), 1u);
  EXPECT_DOUBLE_EQ(r.angles[0], 39.5 * degree);
  EXPECT_DOUBLE_EQ(run.solver->meshAngles()[0], 39.5 * degree);
  EXPECT_DOUBLE_EQ(run.solver->bodies()[0].angle, 40.0 * degree);
}
