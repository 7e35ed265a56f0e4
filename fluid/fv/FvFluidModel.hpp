#pragma once
/// \file FvFluidModel.hpp
/// The finite-volume fluid model ("[fluid] model = \"fv\"") behind the FluidModel interface,
/// and the stand-alone run without coupling.

#include "fluid/FluidModel.hpp"

#include <filesystem>
#include <memory>

namespace fsi::common {
class Config;
}

namespace fsi::fluid {

/// Builds the finite-volume model: reads and checks every `[fluid]` key, reads the mesh and
/// checks it against the patches. Throws one fsi::Error before any step on a bad case.
/// `outputDir` receives forces.csv, probes.csv, flow.csv and VTK files (empty: no files).
std::unique_ptr<FluidModel> makeFvFluidModel(const common::Config& config, const std::filesystem::path& outputDir);

/// Runs `[time] dt` steps up to `[time] end` with the bodies at rest, writing the model's
/// outputs to `outputDir`; returns the process exit code (0 on success).
int runFvStandalone(const common::Config& config, const std::filesystem::path& outputDir);

} // namespace fsi::fluid
