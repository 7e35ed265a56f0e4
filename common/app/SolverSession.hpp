#pragma once
/// \file SolverSession.hpp
/// The command loop of a solver process (fluid or structure): waits for the coupler's
/// commands of its run, solves, answers, and reports failures to the other processes.

#include "common/Log.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/transport/PeerMonitor.hpp"

#include <functional>
#include <optional>
#include <string>

namespace fsi::common {

/// What a solver does for each command; `solve` handles Advance and Repeat (the command says which).
template <class Output> struct SolverCallbacks {
  std::function<Output(const transport::Command&)> solve;  ///< returns the answer (header filled in by the session)
  std::function<void(const transport::Command&)> accept;   ///< window accepted
  std::function<void()> stop;                              ///< run ended: finish outputs
};

/// Serves commands addressed to `self` until Stop. A window is accepted by an explicit Accept,
/// or implicitly by the Advance of a later window or by Stop (so the coupler need not send an
/// Accept per window). Any exception is published as a Failed status (so the others stop) and rethrown.
/// The fluid (`self` = Fluid) also reads the structure's kinematics, for commands whose input
/// comes straight from the structure (one hop less per window).
/// `setup` builds the solver and returns its callbacks; it runs once heartbeats are going, so a
/// long set-up (a large mesh) does not look like a dead process, and a failing one is reported.
template <class Output>
void serveCommands(transport::Role self, const std::string& runId, const transport::HeartbeatSettings& hb,
                   const char* outputTopic, const std::function<SolverCallbacks<Output>()>& setup) {
  using namespace transport;
  Participant participant(runId);
  const Role other = self == Role::Fluid ? Role::Structure : Role::Fluid;
  PeerMonitor monitor(participant, self, {Role::Coupler, other}, hb);
  Reader<Command> commands(participant, topics::command);
  Writer<Output> output(participant, outputTopic);
  std::optional<Reader<Kinematics>> structureOutput;
  if (self == Role::Fluid) structureOutput.emplace(participant, topics::kinematics);
  try {
    const SolverCallbacks<Output> callbacks = setup();
    monitor.report(State::Ready);
    std::optional<Command> unaccepted; // last window solved and not accepted yet
    auto acceptPending = [&] {
      if (unaccepted) callbacks.accept(*unaccepted);
      unaccepted.reset();
    };
    for (;;) {
      Command cmd = receive(commands, monitor, [&](const Command& c) {
        return c.target == self && c.header.runId == runId;
      });
      if (cmd.kinematicsFromStructure) {
        FSI_CHECK(structureOutput.has_value(), processName(self), ": a command asks for the structure's kinematics");
        cmd.kinematics = receive(*structureOutput, monitor, [&](const Kinematics& k) {
                           return k.header.sameStep(cmd.header);
                         }).bodies;
      }
      if (cmd.action == Action::Stop) {
        acceptPending();
        callbacks.stop();
        monitor.report(State::Finished, cmd.header.window, cmd.header.iteration);
        logInfo("stopped by the coupler at window ", cmd.header.window);
        return;
      }
      if (cmd.action == Action::Accept) {
        if (unaccepted && unaccepted->header.window == cmd.header.window) acceptPending();
        continue;
      }
      if (cmd.action == Action::Advance) acceptPending();
      Output out = callbacks.solve(cmd);
      unaccepted = cmd;
      out.header = cmd.header;
      output.write(out);
      monitor.report(State::Running, cmd.header.window, cmd.header.iteration);
    }
  } catch (const std::exception& e) {
    const auto reported = logFailure(e);
    monitor.report(State::Failed, 0, 0, e.what());
    // Give the failure report time to reach the others before the participant goes away.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    throw reported;
  }
}

} // namespace fsi::common
