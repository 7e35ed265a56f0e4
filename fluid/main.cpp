/// \file main.cpp
/// fsi-fluid: serves the coupler's commands with the fluid model of the case, or runs it alone.

#include "common/Log.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/app/RunOutput.hpp"
#include "common/app/SolverSession.hpp"
#include "fluid/FluidModel.hpp"
#if FSI_HAVE_FV
#include "fluid/fv/FvFluidModel.hpp"
#endif

using namespace fsi;

namespace {

std::vector<std::string> fluidSections() {
  auto s = common::runSections;
  s.push_back("fluid");
  return s;
}

int fluidMain(int argc, char** argv) {
  const auto options = common::parseProcessOptions(argc, argv, "fsi-fluid", true);
  const auto config = common::Config::load(options.caseFile, options.overrides);
  const auto run = common::readRunSettings(config, options.outputDir);
  std::filesystem::create_directories(run.outputDir);
  if (options.standalone) {
#if FSI_HAVE_FV
    FSI_CHECK(config.text("fluid.model", std::nullopt) == "fv", config.where("fluid.model"),
              ": --standalone runs the finite-volume model only (model = \"fv\")");
    return fluid::runFvStandalone(config, run.outputDir);
#else
    throw Error("fsi-fluid: --standalone needs the finite-volume solver, which this build lacks");
#endif
  }
  auto model = fluid::makeFluidModel(config, run.outputDir);
  config.rejectUnknown(fluidSections());

  common::SolverCallbacks<transport::Loads> callbacks;
  callbacks.solve = [&](const transport::Command& cmd) {
    if (cmd.action == transport::Action::Advance) model->saveState();
    else model->restoreState();
    return fluid::loadsMessage(model->advance(cmd.t, cmd.dt, cmd.kinematics));
  };
  callbacks.accept = [&](const transport::Command& cmd) { model->accept(cmd.t + cmd.dt); };
  callbacks.stop = [&] { model->finish(); };
  common::logInfo("case ", config.file().string(), ", model ", config.text("fluid.model", std::nullopt));
  common::serveCommands(transport::Role::Fluid, options.runId, options.heartbeat, transport::topics::loads,
                        callbacks);
  return 0;
}

} // namespace

int main(int argc, char** argv) { return common::runMain("fsi-fluid", fluidMain, argc, argv); }
