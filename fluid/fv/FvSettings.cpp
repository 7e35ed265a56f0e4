#include "fluid/fv/FvSettings.hpp"

#include "common/Config.hpp"
#include "common/Error.hpp"
#include "fluid/fv/motion/MeshMotion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fsi::fluid::fv {

namespace {
using common::Config;
using common::Range;

Vec3 vec3(const Config& c, const std::string& key, std::optional<Vec3> def) {
  std::optional<std::vector<double>> d;
  if (def) d = std::vector<double>{def->x(), def->y(), def->z()};
  const auto v = c.reals(key, d, {}, 3);
  return Vec3(v[0], v[1], v[2]);
}

constexpr double degree = std::numbers::pi / 180.0;

Vec3 direction(const Config& c, const std::string& key, std::optional<Vec3> def) {
  const Vec3 v = vec3(c, key, def);
  FSI_CHECK(v.norm() > 0.0, c.where(key), " must be a non-zero vector");
  return v.normalized();
}

/// The `windkessel` sub-table of the pressure patch `base`.
void readWindkessel(const Config& c, const std::string& base, PatchSpec& bc) {
  const std::string w = base + ".windkessel";
  FSI_CHECK(bc.type == PatchType::PressureOutlet, c.where(w), ": a Windkessel needs type = \"pressure_outlet\"");
  for (const char* key : {"pressure", "pressure_table", "pressure_amplitude", "pressure_kind"})
    FSI_CHECK(!c.has(base + "." + key), c.where(base + "." + key), ": the patch's pressure comes from its [",
              w.substr(std::string("fluid.").size()), "] table; give one or the other");
  WindkesselSpec k;
  k.proximalResistance = c.real(w + ".proximal_resistance", std::nullopt, Range::closed(0.0, 1e15), "Pa s/m^3");
  k.compliance = c.real(w + ".compliance", std::nullopt, Range::positive(), "m^3/Pa");
  k.distalResistance = c.real(w + ".distal_resistance", std::nullopt, Range::positive(), "Pa s/m^3");
  k.distalPressure = c.real(w + ".distal_pressure", 0.0, {}, "Pa");
  k.initialPressure = c.real(w + ".initial_pressure", k.distalPressure, {}, "Pa");
  bc.windkessel = k;
}

PatchSpec readPatch(const Config& c, const std::string& base) {
  PatchSpec bc;
  const std::string type = c.text(base + ".type", std::nullopt,
                                  {"wall", "velocity_inlet", "pressure_inlet", "pressure_outlet", "symmetry", "empty"});
  if (type == "wall") {
    bc.type = PatchType::Wall;
    bc.wallVelocity = vec3(c, base + ".velocity", Vec3::Zero());
    bc.meshSlideWithin = c.real(base + ".mesh_slides_within", 0.0, Range::closed(0.0, 1e3), "m");
    const bool point = c.has(base + ".mesh_slide_axis_point"), along = c.has(base + ".mesh_slide_axis_direction");
    if (point || along) {
      FSI_CHECK(point && along, c.where(base + (point ? ".mesh_slide_axis_point" : ".mesh_slide_axis_direction")),
                ": give both mesh_slide_axis_point and mesh_slide_axis_direction (the axis the wall is a surface of "
                "revolution about)");
      FSI_CHECK(bc.meshSlideWithin > 0.0, c.where(base + ".mesh_slide_axis_point"),
                ": the wall's nodes slide only with mesh_slides_within > 0");
      bc.meshSlideAxis = std::pair{vec3(c, base + ".mesh_slide_axis_point", std::nullopt),
                                   direction(c, base + ".mesh_slide_axis_direction", std::nullopt)};
    }
  } else if (type == "velocity_inlet") {
    bc.type = PatchType::VelocityInlet;
    const std::string profile = c.text(base + ".profile", "uniform", {"uniform", "parabolic", "parabolic_channel", "parabolic_duct"});
    if (c.has(base + ".speed_table")) {
      bc.speedTable = std::make_shared<common::TimeTable>(common::TimeTable::read(
          c.existingFile(base + ".speed_table"), c.boolean(base + ".table_periodic", false)));
    } else {
      bc.speed = c.real(base + ".speed", std::nullopt, {}, "m/s");
    }
    if (c.has(base + ".direction")) bc.direction = direction(c, base + ".direction", std::nullopt);
    if (profile != "uniform") {
      bc.profile = profile == "parabolic"           ? InletProfile::Parabolic
                   : profile == "parabolic_channel" ? InletProfile::ParabolicChannel
                                                    : InletProfile::ParabolicDuct;
      bc.centre = vec3(c, base + ".centre", std::nullopt);
      bc.radius = c.real(base + ".radius", std::nullopt, Range::positive(), "m");
      if (bc.profile != InletProfile::Parabolic) bc.across = direction(c, base + ".across", std::nullopt);
    }
  } else if (type == "pressure_inlet" || type == "pressure_outlet") {
    bc.type = type == "pressure_inlet" ? PatchType::PressureInlet : PatchType::PressureOutlet;
    const auto subs = c.subsections(base);
    if (std::find(subs.begin(), subs.end(), "windkessel") != subs.end()) {
      readWindkessel(c, base, bc);
      return bc;
    }
    bc.totalPressure = c.text(base + ".pressure_kind", "static", {"static", "total"}) == "total";
    if (c.has(base + ".pressure_table")) {
      bc.pressureTable = std::make_shared<common::TimeTable>(common::TimeTable::read(
          c.existingFile(base + ".pressure_table"), c.boolean(base + ".table_periodic", false)));
    } else {
      bc.pressure = c.real(base + ".pressure", 0.0, {}, "Pa");
      bc.pressureAmplitude = c.real(base + ".pressure_amplitude", 0.0, {}, "Pa");
      if (bc.pressureAmplitude != 0.0) {
        bc.angularFrequency = c.real(base + ".angular_frequency", std::nullopt, Range::positive(), "rad/s");
        bc.phase = c.real(base + ".phase", 0.0, {}, "rad");
      }
    }
  } else if (type == "symmetry") {
    bc.type = PatchType::Symmetry;
  } else {
    bc.type = PatchType::Empty;
  }
  return bc;
}
BodySpec readBody(const Config& c, const std::string& name) {
  const std::string base = "fluid.bodies." + name;
  BodySpec b;
  b.name = name;
  b.patch = c.text(base + ".patch", std::nullopt);
  b.axis.point = vec3(c, base + ".axis_point", std::nullopt);
  b.axis.direction = direction(c, base + ".axis_direction", std::nullopt);
  b.meshAngle = c.real(base + ".mesh_angle_deg", 0.0, Range::closed(-180.0, 180.0), "deg") * degree;
  b.angleParameter = c.text(base + ".angle_parameter", "");
  // the motion of a run without the structure
  if (c.has(base + ".angle_table")) {
    b.prescribed.tableDeg = std::make_shared<common::TimeTable>(common::TimeTable::read(
        c.existingFile(base + ".angle_table"), c.boolean(base + ".table_periodic", false)));
    const auto [lo, hi] = b.prescribed.tableDeg->valueRange();
    FSI_CHECK(lo >= -180.0 && hi <= 180.0, c.where(base + ".angle_table"), ": angles from ", lo, " to ", hi,
              " deg; accepted are angles in [-180, 180] deg");
  } else {
    b.prescribed.mean = c.real(base + ".angle_deg", b.meshAngle / degree, Range::closed(-180.0, 180.0), "deg") * degree;
    b.prescribed.amplitude = c.real(base + ".amplitude_deg", 0.0, Range::closed(-180.0, 180.0), "deg") * degree;
    b.prescribed.frequency =
        c.real(base + ".frequency", 0.0, b.prescribed.amplitude != 0.0 ? Range::positive() : Range::nonNegative(), "Hz");
    b.prescribed.phase = c.real(base + ".phase_deg", 0.0, Range::closed(-360.0, 360.0), "deg") * degree;
  }
  return b;
}

PressureDifferenceSpec readPressureDifference(const Config& c, const BodySpec& body, const std::string& name) {
  const std::string base = "fluid.bodies." + body.name + ".pressure_difference." + name;
  PressureDifferenceSpec d;
  d.body = body.name;
  d.meshAngle = body.meshAngle;
  d.name = name;
  d.point = vec3(c, base + ".point", std::nullopt);
  d.outerNormal = direction(c, base + ".outer_normal", std::nullopt);
  d.radius = c.real(base + ".radius", std::nullopt, Range::positive(), "m");
  return d;
}

/// [from, to] of a Courant-number blend: two increasing non-negative numbers.
std::array<double, 2> courantRange(const Config& c, const std::string& key) {
  const auto co = c.reals(key, std::nullopt, Range::nonNegative(), 2);
  FSI_CHECK(co[0] < co[1], c.where(key), " must be two increasing Courant numbers [from, to], not [", co[0], ", ",
            co[1], "]");
  return {co[0], co[1]};
}

} // namespace

std::vector<std::string> numericsKeys() {
  std::vector<std::string> keys;
  for (const char* k : {"convection", "convection_upwind_courant", "rhie_chow_carry_courant", "convecting_flux",
                        "gradient", "skewness_gradient", "outer_correctors", "non_orthogonal_correctors",
                        "non_orthogonal_limit", "momentum_tolerance", "momentum_max_iterations", "pressure_solver",
                        "cholmod_max_cells", "pressure_tolerance", "pressure_relative_tolerance", "pressure_reuse",
                        "pressure_max_iterations", "remesh.max_non_orthogonality", "remesh.max_skewness",
                        "remesh.min_volume_ratio"})
    keys.push_back(std::string("fluid.") + k);
  return keys;
}

void readFvSettings(const Config& c, FvSettings& s, FvOutputSettings& o) {
  o.mesh = c.existingFile("fluid.mesh");
  const bool geometry = o.mesh.extension() == ".geo";
  o.meshParameters.clear();
  for (const auto& name : c.keys("fluid.mesh_parameters"))
    o.meshParameters[name] = c.real("fluid.mesh_parameters." + name, std::nullopt);
  FSI_CHECK(o.meshParameters.empty() || geometry, c.where("fluid.mesh_parameters"),
            ": numbers for a geometry script, but the mesh ", o.mesh.filename().string(), " is not a .geo script");
  s.density = c.real("fluid.density", 1060.0, Range::positive(), "kg/m^3");
  s.viscosity = c.real("fluid.viscosity", 3.5e-3, Range::positive(), "Pa s");
  const std::string conv =
      c.text("fluid.convection", "limited_linear_upwind", {"upwind", "linear_upwind", "limited_linear_upwind"});
  s.convection = conv == "upwind"          ? ConvectionScheme::Upwind
                 : conv == "linear_upwind" ? ConvectionScheme::LinearUpwind
                                           : ConvectionScheme::LimitedLinearUpwind;
  if (c.has("fluid.convection_upwind_courant")) {
    s.convectionUpwindCourant = courantRange(c, "fluid.convection_upwind_courant");
    FSI_CHECK(s.convection != ConvectionScheme::Upwind, c.where("fluid.convection_upwind_courant"),
              " blends a higher-order convection scheme, but [fluid] convection = \"upwind\"");
  }
  if (c.has("fluid.rhie_chow_carry_courant"))
    s.rhieChowCarryCourant = courantRange(c, "fluid.rhie_chow_carry_courant");
  s.convectingFlux = c.text("fluid.convecting_flux", "extrapolated", {"extrapolated", "old"}) == "old"
                        ? ConvectingFlux::Old
                        : ConvectingFlux::Extrapolated;
  s.gradient = c.text("fluid.gradient", "least_squares", {"least_squares", "gauss"}) == "gauss"
                   ? GradientScheme::Gauss
                   : GradientScheme::LeastSquares;
  s.skewnessGradient = c.text("fluid.skewness_gradient", "cell", {"cell", "corrected_gauss"}) == "corrected_gauss"
                           ? SkewnessGradient::CorrectedGauss
                           : SkewnessGradient::Cell;
  s.bdf2 = c.text("fluid.time_scheme", "bdf2", {"bdf2", "euler"}) == "bdf2";
  s.outerCorrectors = static_cast<int>(c.integer("fluid.outer_correctors", 1, Range::closed(1, 100)));
  s.nonOrthCorrectors = static_cast<int>(c.integer("fluid.non_orthogonal_correctors", 1, Range::closed(0, 10)));
  s.nonOrthLimit = c.real("fluid.non_orthogonal_limit", 1.0, Range::closed(0.0, 1.0));
  s.momentumTolerance = c.real("fluid.momentum_tolerance", 1e-8, Range::leftOpen(0.0, 1.0));
  s.momentumMaxIterations = static_cast<int>(c.integer("fluid.momentum_max_iterations", 200, Range::closed(1, 1e6)));
  s.pressureSolver = c.text("fluid.pressure_solver", "auto", {"auto", "cholmod", "pcg", "amg"});
  s.cholmodMaxCells = static_cast<int>(c.integer("fluid.cholmod_max_cells", 150000, Range::closed(0, 1e9)));
  s.pressureTolerance = c.real("fluid.pressure_tolerance", 1e-8, Range::leftOpen(0.0, 1.0));
  s.pressureRelativeTolerance = c.real("fluid.pressure_relative_tolerance", 0.0, Range{0.0, 1.0, false, true});
  s.pressureReuse = c.boolean("fluid.pressure_reuse", true);
  s.pressureMaxIterations = static_cast<int>(c.integer("fluid.pressure_max_iterations", 1000, Range::closed(1, 1e6)));
  s.initialVelocity = vec3(c, "fluid.initial_velocity", Vec3::Zero());
  s.initialPressure = c.real("fluid.initial_pressure", 0.0, {}, "Pa");

  s.patches.clear();
  for (const auto& name : c.subsections("fluid.patches")) s.patches[name] = readPatch(c, "fluid.patches." + name);
  FSI_CHECK(!s.patches.empty(), c.where("fluid.patches"), ": no [fluid.patches.<name>] sections (one per mesh patch)");

  s.bodies.clear();
  for (const auto& name : c.subsections("fluid.bodies")) s.bodies.push_back(readBody(c, name));
  const std::string method = c.text("fluid.motion.method", s.bodies.empty() ? "none" : "smoothing",
                                    meshMotionNames());
  s.motion.method = method;
  s.motion.blend = c.text("fluid.motion.blend", "rotation", {"rotation", "displacement"});
  s.motion.diffusivityExponent = c.real("fluid.motion.diffusivity_exponent", 2.0, Range::closed(0.0, 4.0));
  FSI_CHECK(method == "none" || !s.bodies.empty(), c.where("fluid.motion.method"), " = \"", method,
            "\" moves the mesh with the bodies, but there is no [fluid.bodies.<name>] section");
  FSI_CHECK(method != "rigid" || s.bodies.size() == 1, c.where("fluid.motion.method"),
            " = \"rigid\" turns the whole mesh with one body; the case has ", s.bodies.size(),
            " (use \"smoothing\")");
  bool allAngles = !s.bodies.empty();
  for (const auto& b : s.bodies) allAngles = allAngles && !b.angleParameter.empty();
  o.remesh.enabled = c.boolean("fluid.remesh.enabled", method != "none" && geometry && allAngles);
  FSI_CHECK(!o.remesh.enabled || (method != "none" && geometry && allAngles), c.where("fluid.remesh.enabled"),
            " needs a moving mesh from a .geo geometry script (fluid.mesh) and an angle_parameter for every body");
  o.remesh.maxNonOrthogonality = c.real("fluid.remesh.max_non_orthogonality", 75.0, Range::leftOpen(0.0, 90.0), "deg");
  o.remesh.maxSkewness = c.real("fluid.remesh.max_skewness", 6.0, Range::positive());
  o.remesh.minVolumeRatio = c.real("fluid.remesh.min_volume_ratio", 0.1, Range::leftOpen(0.0, 1.0));
  for (const auto& b : s.bodies)
    FSI_CHECK(method == "none" || c.has("fluid.bodies." + b.name + ".mesh_angle_deg"),
              c.where("fluid.bodies." + b.name + ".mesh_angle_deg"),
              " is required when the mesh moves: the body's angle in the mesh file, in degrees");
  o.probes.clear();
  for (const auto& name : c.subsections("fluid.probes"))
    o.probes.push_back({name, vec3(c, "fluid.probes." + name + ".point", std::nullopt)});
  o.flowRatePatch = c.text("fluid.flow_rate_patch", "");
  o.upstreamPatch = c.text("fluid.upstream_patch", "");
  o.downstreamPatch = c.text("fluid.downstream_patch", "");
  o.momentPoint = vec3(c, "fluid.output.moment_point", Vec3::Zero());
  o.vtkInterval = static_cast<int>(c.integer("fluid.output.vtk_interval", 0, Range::closed(0, 1e9)));
  o.vtkAngles = c.reals("fluid.output.vtk_angles_deg", std::vector<double>{}, Range::closed(-180.0, 180.0));
  for (double& a : o.vtkAngles) a *= degree;
  FSI_CHECK(o.vtkAngles.empty() || !s.bodies.empty(), c.where("fluid.output.vtk_angles_deg"),
            ": snapshots at body angles need a [fluid.bodies.<name>] section");
  o.pressureDifferences.clear();
  for (const auto& b : s.bodies)
    for (const auto& name : c.subsections("fluid.bodies." + b.name + ".pressure_difference"))
      o.pressureDifferences.push_back(readPressureDifference(c, b, name));
  o.forcesInterval = static_cast<int>(c.integer("fluid.output.forces_interval", 1, Range::closed(1, 1e9)));
}

void checkAgainstMesh(const FvSettings& s, const FvOutputSettings& o, const Mesh& mesh) {
  std::vector<std::string> names;
  for (const auto& p : mesh.patches()) names.push_back(p.name);
  checkAgainstPatches(s, o, names);
}

void checkAgainstPatches(const FvSettings& s, const FvOutputSettings& o, const std::vector<std::string>& names) {
  const auto has = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  std::string missing, all;
  for (const auto& p : names) {
    if (!s.patches.count(p)) missing += (missing.empty() ? "" : ", ") + p;
    all += (all.empty() ? "" : ", ") + p;
  }
  FSI_CHECK(missing.empty(), "mesh patches without a boundary condition ([fluid.patches.<name>]): ", missing);
  for (const auto& [name, bc] : s.patches)
    FSI_CHECK(has(name), "[fluid.patches.", name, "]: the mesh has no patch '", name, "' (its patches: ", all, ")");
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const BodySpec& b = s.bodies[i];
    FSI_CHECK(has(b.patch), "[fluid.bodies.", b.name, "] patch = \"", b.patch, "\": the mesh has no such patch (its patches: ",
              all, ")");
    FSI_CHECK(s.patches.at(b.patch).type == PatchType::Wall, "[fluid.bodies.", b.name, "] patch '", b.patch,
              "' is a ", patchTypeName(s.patches.at(b.patch).type), " patch; a body's patch must be a wall");
    FSI_CHECK(s.patches.at(b.patch).meshSlideWithin == 0.0, "[fluid.patches.", b.patch, "] mesh_slides_within is set, ",
              "but the patch is body '", b.name, "''s wall, whose nodes turn with the body");
    for (std::size_t j = 0; j < i; ++j)
      FSI_CHECK(s.bodies[j].patch != b.patch, "[fluid.bodies.", b.name, "] and [fluid.bodies.", s.bodies[j].name,
                "] name the same patch '", b.patch, "'");
  }
  for (const auto& [key, value] : {std::pair{"flow_rate_patch", &o.flowRatePatch}, std::pair{"upstream_patch", &o.upstreamPatch},
                                    std::pair{"downstream_patch", &o.downstreamPatch}})
    FSI_CHECK(value->empty() || has(*value), "[fluid] ", key, " = \"", *value, "\": the mesh has no such patch (its patches: ",
              all, ")");
  FSI_CHECK(o.upstreamPatch.empty() == o.downstreamPatch.empty(),
            "[fluid] upstream_patch and downstream_patch must be given together");
}

} // namespace fsi::fluid::fv
