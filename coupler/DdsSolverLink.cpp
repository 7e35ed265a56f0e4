#include "coupler/DdsSolverLink.hpp"

#include "common/Log.hpp"

namespace fsi::coupler {

using namespace transport;

DdsSolverLink::DdsSolverLink(const std::string& runId, const HeartbeatSettings& heartbeat)
    : runId_(runId), participant_(std::make_unique<transport::Participant>(runId)) {
  monitor_ = std::make_unique<PeerMonitor>(*participant_, transport::Role::Coupler,
                                           std::vector{transport::Role::Fluid, transport::Role::Structure},
                                           heartbeat);
  commands_ = std::make_unique<Writer<Command>>(*participant_, topics::command);
  kinematics_ = std::make_unique<Reader<Kinematics>>(*participant_, topics::kinematics);
  loads_ = std::make_unique<Reader<Loads>>(*participant_, topics::loads);
  monitor_->report(State::Ready);
  monitor_->waitForPeers(State::Ready);
  monitor_->report(State::Running);
  common::logInfo("fsi-fluid and fsi-structure are ready");
}

DdsSolverLink::~DdsSolverLink() = default;

Command DdsSolverLink::command(const Step& step, transport::Role target, Action action) const {
  Command c;
  c.header = Header{runId_, step.window, step.iteration};
  c.target = target;
  c.action = action;
  c.t = step.t;
  c.dt = step.dt;
  return c;
}

Kinematics DdsSolverLink::solveStructure(const Step& step, const std::vector<BodyLoads>& loads) {
  Command c = command(step, transport::Role::Structure, step.action);
  c.loads = loads;
  commands_->write(c);
  return receive(*kinematics_, *monitor_, [&](const Kinematics& k) { return k.header.sameStep(c.header); });
}

Loads DdsSolverLink::solveFluid(const Step& step, const std::vector<BodyKinematics>& kinematics) {
  Command c = command(step, transport::Role::Fluid, step.action);
  c.kinematics = kinematics;
  commands_->write(c);
  return receive(*loads_, *monitor_, [&](const Loads& l) { return l.header.sameStep(c.header); });
}

std::pair<Kinematics, Loads> DdsSolverLink::solveStructureThenFluid(const Step& step,
                                                                    const std::vector<BodyLoads>& loads) {
  Command s = command(step, transport::Role::Structure, step.action);
  s.loads = loads;
  Command f = command(step, transport::Role::Fluid, step.action);
  f.kinematicsFromStructure = true;
  commands_->write(s);
  commands_->write(f);
  auto k = receive(*kinematics_, *monitor_, [&](const Kinematics& x) { return x.header.sameStep(s.header); });
  auto l = receive(*loads_, *monitor_, [&](const Loads& x) { return x.header.sameStep(f.header); });
  return {std::move(k), std::move(l)};
}

void DdsSolverLink::accept(const Step& step) {
  // The solvers take the next window's Advance (or Stop) as the acceptance of this one:
  // no message is needed here, which saves two samples per window.
  monitor_->report(State::Running, step.window, step.iteration);
}

void DdsSolverLink::stop(const Step& step) {
  commands_->write(command(step, transport::Role::Structure, Action::Stop));
  commands_->write(command(step, transport::Role::Fluid, Action::Stop));
  monitor_->waitForPeers(State::Finished);
  monitor_->report(State::Finished, step.window, step.iteration);
}

void DdsSolverLink::reportFailure(const std::string& error) {
  monitor_->report(State::Failed, 0, 0, error);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

} // namespace fsi::coupler
