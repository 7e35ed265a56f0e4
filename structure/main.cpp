/// \file main.cpp
/// fsi-structure: advances the valve's hinged bodies under the moments sent by the coupler.

#include "common/CsvWriter.hpp"
#include "common/Log.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/app/RunOutput.hpp"
#include "common/app/SolverSession.hpp"
#include "structure/StructureModel.hpp"

#include <cmath>

using namespace fsi;

namespace {

/// Moments in the model's body order, from loads named by body.
std::vector<double> momentsInOrder(const structure::StructureModel& model, const std::vector<transport::BodyLoads>& loads) {
  const auto& names = model.bodyNames();
  std::vector<double> m(names.size(), 0.0);
  if (loads.empty()) return m; // first window of a run: no load known yet
  FSI_CHECK(loads.size() == names.size(), "fsi-structure: received loads for ", loads.size(), " bodies, the model has ",
            names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool found = false;
    for (const auto& l : loads)
      if (l.body == names[i]) {
        m[i] = l.moment();
        found = true;
      }
    FSI_CHECK(found, "fsi-structure: no load received for body \"", names[i], "\"");
  }
  return m;
}

transport::Kinematics kinematicsOf(const structure::StructureModel& model) {
  transport::Kinematics k;
  const auto state = model.state();
  for (std::size_t i = 0; i < state.size(); ++i)
    k.bodies.push_back({model.bodyNames()[i], state[i].theta, state[i].omega, state[i].alpha,
                        state[i].stop != structure::StopSide::None});
  return k;
}

int structureMain(int argc, char** argv) {
  const auto options = common::parseProcessOptions(argc, argv, "fsi-structure", false);
  const auto config = common::Config::load(options.caseFile, options.overrides);
  const auto run = common::readRunSettings(config, options.outputDir);
  auto model = structure::makeStructureModel(config);
  auto sections = common::runSections;
  sections.push_back("structure");
  config.rejectUnknown(sections);
  std::filesystem::create_directories(run.outputDir);
  common::CsvWriter events(run.outputDir / "events.csv", {"time", "body", "stop", "event", "impact_velocity"});

  common::SolverCallbacks<transport::Kinematics> callbacks;
  callbacks.solve = [&](const transport::Command& cmd) {
    if (cmd.action == transport::Action::Advance) model->saveState();
    else model->restoreState();
    model->advance(cmd.t, cmd.dt, momentsInOrder(*model, cmd.loads));
    return kinematicsOf(*model);
  };
  callbacks.accept = [&](const transport::Command&) {
    model->accept();
    for (const auto& e : model->takeEvents()) {
      common::logInfo("t = ", e.time, " s: ", e.body, e.release ? " leaves the " : " hits the ", structure::stopName(e.stop),
                      " stop", e.release ? "" : common::concat(" at ", e.impactVelocity, " rad/s"));
      events.rowText({common::formatNumber(e.time), e.body, structure::stopName(e.stop), e.release ? "release" : "impact",
                      common::formatNumber(e.impactVelocity)});
    }
  };
  callbacks.stop = [] {};
  std::string names;
  for (const auto& n : model->bodyNames()) names += " " + n;
  common::logInfo("case ", config.file().string(), ", bodies:", names);
  common::serveCommands(transport::Role::Structure, options.runId, options.heartbeat,
                        transport::topics::kinematics, callbacks);
  return 0;
}

} // namespace

int main(int argc, char** argv) { return common::runMain("fsi-structure", structureMain, argc, argv); }
