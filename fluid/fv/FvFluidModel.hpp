#pragma once
/// \file FvFluidModel.hpp
/// The finite-volume fluid model ("[fluid] model = \"fv\"") behind the FluidModel interface,
/// and the stand-alone run without coupling.

#include "fluid/FluidModel.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include <memory>

namespace fsi::common {
class Config;
}

namespace fsi::fluid {

/// Builds the finite-volume model: reads and checks every `[fluid]` key, reads the mesh and
/// checks it against the patches. Throws one fsi::Error before any step on a bad case.
/// `outputDir` receives forces.csv, probes.csv, flow.csv and VTK files (empty: no files).
std::unique_ptr<FluidModel> makeFvFluidModel(const common::Config& config, const std::filesystem::path& outputDir);

/// Checks a case of model "fv" without building the model: every `[fluid]` key, and the patch
/// names of the mesh (a geometry script evaluated at the bodies' mesh angles, not meshed) against
/// the patch conditions, bodies and monitored patches. Returns the bodies' names; throws
/// fsi::Error as makeFvFluidModel would. What needs the cells (probes, slab planes) is checked
/// when the model is built.
std::vector<std::string> checkFvCase(const common::Config& config);

/// Angle range a body may take [rad] (its stops), by body name.
using BodyStops = std::map<std::string, std::pair<double, double>>;

/// Runs `[time] dt` steps up to `[time] end` with each body following its prescribed angle
/// (`[fluid.bodies.<b>]` angle_table, or angle_deg + amplitude_deg sin(2 pi frequency t)),
/// writing the model's outputs to `outputDir`; returns the process exit code (0 on success).
/// A prescribed angle outside the body's `stops` (when given) is an error before the first step.
int runFvStandalone(const common::Config& config, const std::filesystem::path& outputDir,
                    const BodyStops& stops = {});

} // namespace fsi::fluid
