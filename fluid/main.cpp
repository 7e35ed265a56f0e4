/// \file main.cpp
/// fsi-fluid: serves the coupler's commands with the fluid model of the case, or runs it alone.

#include "common/FaultInjection.hpp"
#include "common/Log.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/app/RunCheckpoint.hpp"
#include "common/app/SolverSession.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/transport/SampleCheck.hpp"
#include "fluid/FluidModel.hpp"
#include "fluid/fv/FvFluidModel.hpp"
#include "structure/StructureModel.hpp"

using namespace fsi;

namespace {

/// The loads must be finite: a solution that is not has diverged, and the run stops.
void checkResult(const fluid::FluidResult& r, const transport::Command& cmd) {
  transport::Loads l = fluid::loadsMessage(r);
  std::vector<std::string> names;
  for (const auto& b : l.bodies) names.push_back(b.body);
  const std::string problem = transport::loadsMessageProblem(l, names);
  FSI_CHECK(problem.empty(), "the fluid solution diverged in window ", cmd.header.window, " (t = ", cmd.t, " s): ",
            problem);
}

/// The structure's stops by body name (empty without a [structure] section).
fluid::BodyStops structureStops(const common::Config& config) {
  if (!config.has("structure")) return {};
  return structure::stopsByBody(*structure::makeStructureModel(config));
}

int fluidMain(int argc, char** argv) {
  auto [options, config, run, resumed] = common::loadProcessCase(argc, argv, "fsi-fluid", true);
  if (options.standalone) {
    FSI_CHECK(config.text("fluid.model", std::nullopt) == "fv", config.where("fluid.model"),
              ": --standalone runs the finite-volume model only (model = \"fv\")");
    // a prescribed motion stays within the structure's stops
    return fluid::runFvStandalone(config, run.outputDir, structureStops(config));
  }
  std::unique_ptr<fluid::FluidModel> model;
  bool refusedOnRequest = false; // FSI_FAULT "refuse" acts once
  common::SessionSettings session{transport::Role::Fluid, options.runId, options.heartbeat, run,
                                  structure::bodyNamesOf(config), resumed ? resumed->window + 1 : 0};
  const std::function<common::SolverCallbacks<transport::Loads>()> setup = [&] {
    model = fluid::makeFluidModel(config, run.outputDir);
    model->setAngleLimits(structureStops(config)); // a remesh makes the geometry within the stops
    config.rejectUnknown(common::runSectionsAnd("fluid"));
    if (resumed)
      common::restoreFromPart(*resumed, options.resume, [&](common::ByteReader& in) { model->readCheckpoint(in); });
    common::logInfo("case ", config.file().string(), ", model ", config.text("fluid.model", std::nullopt));
    common::SolverCallbacks<transport::Loads> callbacks;
    callbacks.solve = [&](const transport::Command& cmd) {
      common::startSolve(*model, cmd.action);
      if (cmd.header.iteration == 1 && !refusedOnRequest && common::faultRequested("fluid", "refuse", cmd.header.window)) {
        refusedOnRequest = true;
        common::logWarning("FSI_FAULT: the kinematics of window ", cmd.header.window,
                           ", iteration 1 are refused (a test asked for this fault)");
        return fluid::loadsMessage(fluid::refusedResult(cmd.kinematics, "refused on request (FSI_FAULT)"));
      }
      const fluid::FluidResult r = model->advance(cmd.t, cmd.dt, cmd.kinematics);
      checkResult(r, cmd);
      return fluid::loadsMessage(r);
    };
    callbacks.accept = [&](const transport::Command& cmd) { model->accept(cmd.t + cmd.dt); };
    callbacks.stop = [&] { model->finish(); };
    callbacks.checkpoint = [&](common::ByteWriter& out) { model->writeCheckpoint(out); };
    return callbacks;
  };
  common::serveCommands(session, transport::topics::loads, setup);
  return 0;
}

} // namespace

int main(int argc, char** argv) { return common::runMain("fsi-fluid", fluidMain, argc, argv); }
