#pragma once
/// \file SolverSession.hpp
/// The command loop of a solver process (fluid or structure): waits for the coupler's
/// commands of its run, checks them, solves, answers, writes its part of checkpoints, and
/// reports failures to the other processes.

#include "common/FaultInjection.hpp"
#include "common/Log.hpp"
#include "common/LongOperation.hpp"
#include "common/ProcessPhase.hpp"
#include "common/app/CommandCheck.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/app/RunCheckpoint.hpp"
#include "common/checkpoint/ByteWriter.hpp"
#include "common/checkpoint/CheckpointStore.hpp"
#include "common/transport/PeerMonitor.hpp"
#include "common/transport/SampleCheck.hpp"

#include <cmath>
#include <functional>
#include <optional>
#include <string>

namespace fsi::common {

/// What a solver does for each command; `solve` handles Advance and Repeat (the command says which).
template <class Output> struct SolverCallbacks {
  std::function<Output(const transport::Command&)> solve;  ///< returns the answer (header filled in by the session)
  std::function<void(const transport::Command&)> accept;   ///< window accepted
  std::function<void()> stop;                              ///< run ended: finish outputs
  std::function<void(ByteWriter&)> checkpoint;             ///< writes the model's state after the accepted window
};

/// Serves commands addressed to `settings.self` until Stop. A window is accepted by an explicit
/// Accept, or implicitly by the Advance of a later window, a Checkpoint or Stop (so the coupler
/// need not send an Accept per window). Commands are checked (CommandCheck) and refused ones
/// logged. Any exception is published as a Failed status (so the others stop) and rethrown.
/// The fluid (`self` = Fluid) also reads the structure's kinematics, for commands whose input
/// comes straight from the structure (one hop less per window); those are checked too.
/// `setup` builds the solver and returns its callbacks; it runs once heartbeats are going, so a
/// long set-up (a large mesh) does not look like a dead process, and a failing one is reported.
template <class Output>
void serveCommands(const SessionSettings& settings, const char* outputTopic,
                   const std::function<SolverCallbacks<Output>()>& setup) {
  using namespace transport;
  const Role self = settings.self;
  Participant participant(settings.runId);
  const Role other = self == Role::Fluid ? Role::Structure : Role::Fluid;
  PeerMonitor monitor(participant, self, {Role::Coupler, other}, settings.heartbeat);
  Reader<Command> commands(participant, topics::command);
  Writer<Output> output(participant, outputTopic);
  Writer<CheckpointReport> reports(participant, topics::checkpoint);
  std::optional<Reader<Kinematics>> structureOutput;
  if (self == Role::Fluid) structureOutput.emplace(participant, topics::kinematics);
  RejectionLog rejectedCommands("Command sample"), rejectedKinematics("Kinematics sample");
  const std::string key = roleKey(self);
  try {
    const SolverCallbacks<Output> callbacks = setup();
    setupComplete();
    monitor.report(State::Ready);
    CommandCheck check(settings);
    std::optional<Command> unaccepted; // last window solved and not accepted yet
    auto acceptPending = [&] {
      if (unaccepted) callbacks.accept(*unaccepted);
      unaccepted.reset();
    };
    for (;;) {
      Command cmd = receive(commands, monitor, [&](const Command& c) { return check.judge(c); }, rejectedCommands);
      if (cmd.kinematicsFromStructure) {
        FSI_CHECK(structureOutput.has_value(), processName(self), ": a command asks for the structure's kinematics");
        cmd.kinematics = receive(
                             *structureOutput, monitor,
                             [&](const Kinematics& k) {
                               if (k.header.runId != settings.runId)
                                 return Verdict::reject("it belongs to another run (\"" + k.header.runId.substr(0, 80) + "\")");
                               if (auto p = kinematicsProblem(k.bodies, settings.bodies); !p.empty())
                                 return Verdict::reject(p);
                               const int order = compareSteps(k.header, cmd.header);
                               if (order < 0) return Verdict::skip(); // an iteration this solver does not need
                               if (order > 0)
                                 return Verdict::reject(concat(stepText(k.header), " is a later step (awaiting ",
                                                               stepText(cmd.header), ")"));
                               return Verdict::accept();
                             },
                             rejectedKinematics)
                             .bodies;
      }
      if (cmd.action == Action::Stop) {
        acceptPending();
        callbacks.stop();
        monitor.report(State::Finished, cmd.header.window, cmd.header.iteration);
        logInfo("stopped by the coupler at window ", cmd.header.window);
        return;
      }
      if (cmd.action == Action::Accept) {
        acceptPending();
        continue;
      }
      if (cmd.action == Action::Checkpoint) {
        acceptPending();
        CheckpointReport report{cmd.header, self, "", 0, 0, ""};
        try {
          ByteWriter state;
          callbacks.checkpoint(state);
          const auto folder = CheckpointStore(settings.run.outputDir / "checkpoint").folderOf(cmd.header.window);
          const auto file = writeCheckpointPart(
              folder, makeCheckpointPart(key, cmd.header.window, cmd.t, settings.run.outputDir, state.take()));
          report.file = file.name;
          report.bytes = file.bytes;
          report.crc = file.crc;
        } catch (const std::exception& e) {
          report.error = e.what();
          logWarning("checkpoint of window ", cmd.header.window, " not written: ", e.what());
        }
        reports.write(report);
        continue;
      }
      if (cmd.action == Action::Advance) {
        acceptPending();
        if (faultRequested(key, "hang", cmd.header.window))
          blockForever(concat("the solve of window ", cmd.header.window, " does not return"));
        if (faultRequested(key, "long-operation", cmd.header.window))
          holdLongOperation(concat("the solve of window ", cmd.header.window, " reports ", longOperationFaultSeconds,
                                   " s of remeshing"),
                            longOperationFaultSeconds);
      }
      Output out = callbacks.solve(cmd);
      check.done(cmd);
      unaccepted = cmd;
      out.header = cmd.header;
      out.longOperationSeconds = longOperationStatus().seconds; // the coupler does not count them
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
