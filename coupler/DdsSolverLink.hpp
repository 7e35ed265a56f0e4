#pragma once
/// \file DdsSolverLink.hpp
/// SolverLink to fsi-structure and fsi-fluid over DDS (loopback by default).

#include "common/app/RunOutput.hpp"
#include "common/transport/PeerMonitor.hpp"
#include "common/transport/SampleCheck.hpp"
#include "coupler/SolverLink.hpp"

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace fsi::coupler {

/// Sends commands to the two solver processes of one run and waits for their answers, watching
/// their heartbeats all the while. Every answer is checked (run, bodies, finite values, step);
/// refused ones are logged and never used. An answer that does not come within the watchdog's
/// time (a solver whose heartbeat goes on but whose solve does not return) stops the run naming
/// the solver and the window.
class DdsSolverLink final : public SolverLink {
public:
  /// Joins run `runId` and waits until both solvers are ready. `bodies`: the run's bodies in order.
  DdsSolverLink(const std::string& runId, const transport::HeartbeatSettings& heartbeat,
                std::vector<std::string> bodies, const common::WatchdogSettings& watchdog);
  ~DdsSolverLink() override;
  transport::Kinematics solveStructure(const Step& step, const std::vector<transport::BodyLoads>& loads) override;
  transport::Loads solveFluid(const Step& step, const std::vector<transport::BodyKinematics>& kinematics) override;
  /// Sends both commands at once; the fluid takes the structure's kinematics straight from its topic.
  std::pair<transport::Kinematics, transport::Loads> solveStructureThenFluid(
      const Step& step, const std::vector<transport::BodyLoads>& loads) override;
  /// Records progress only: the solvers accept a window on the next Advance, a Checkpoint or Stop.
  void accept(const Step& step) override;
  void stop(const Step& step) override;
  std::vector<common::CheckpointFile> checkpoint(const Step& step, const std::filesystem::path& folder) override;
  /// Tells the solvers that the coupler failed (they stop at once).
  void reportFailure(const std::string& error);
  /// Seconds an answer may take now (see the README, [watchdog]).
  double answerTimeout() const;

private:
  transport::Command command(const Step& step, transport::Role target, transport::Action action) const;
  /// Deadline of an answer of `who` to the command with header `h`, sent at `sent`; the long
  /// operations `peer` reports meanwhile do not count.
  transport::Deadline deadline(const std::string& who, const transport::Header& h,
                               std::chrono::steady_clock::time_point sent,
                               std::optional<transport::Role> peer = std::nullopt) const;
  /// Records how long an answer took, without the long operations it reports (`longOperationTotal`,
  /// the solver's total in them; the watchdog's automatic timeout learns from the first windows).
  void answered(std::chrono::steady_clock::time_point sent, const transport::Deadline& deadline,
                double longOperationTotal);
  /// Deadlines of the structure's and the fluid's answers; their long operations do not count.
  transport::Deadline structureDeadline(const transport::Header& h, std::chrono::steady_clock::time_point sent) const;
  transport::Deadline fluidDeadline(const transport::Header& h, std::chrono::steady_clock::time_point sent) const;
  transport::Kinematics awaitKinematics(const transport::Header& h, std::chrono::steady_clock::time_point sent,
                                        const transport::Deadline& deadline);
  transport::Loads awaitLoads(const transport::Header& h, std::chrono::steady_clock::time_point sent,
                              const transport::Deadline& deadline);

  std::string runId_;
  std::vector<std::string> bodies_;
  common::WatchdogSettings watchdog_;
  std::unique_ptr<transport::Participant> participant_;
  std::unique_ptr<transport::PeerMonitor> monitor_;
  std::unique_ptr<transport::Writer<transport::Command>> commands_;
  std::unique_ptr<transport::Reader<transport::Kinematics>> kinematics_;
  std::unique_ptr<transport::Reader<transport::Loads>> loads_;
  std::unique_ptr<transport::Reader<transport::CheckpointReport>> reports_;
  transport::RejectionLog rejectedKinematics_{"Kinematics sample"}, rejectedLoads_{"Loads sample"},
      rejectedReports_{"CheckpointReport sample"};
  std::map<transport::Role, double> longOperationTotal_{{transport::Role::Fluid, 0.0},
                                                        {transport::Role::Structure, 0.0}}; // as last answered [s]
  int windowsMeasured_ = 0;     // windows whose answer times calibrate the automatic timeout
  double longestAnswer_ = 0.0;  // longest answer in them [s]
};

} // namespace fsi::coupler
