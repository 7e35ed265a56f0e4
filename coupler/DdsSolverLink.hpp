#pragma once
/// \file DdsSolverLink.hpp
/// SolverLink to fsi-structure and fsi-fluid over DDS (loopback by default).

#include "common/transport/PeerMonitor.hpp"
#include "coupler/SolverLink.hpp"

#include <memory>
#include <string>

namespace fsi::coupler {

/// Sends commands to the two solver processes of one run and waits for their answers,
/// watching their heartbeats all the while.
class DdsSolverLink final : public SolverLink {
public:
  /// Joins run `runId` and waits until both solvers are ready.
  DdsSolverLink(const std::string& runId, const transport::HeartbeatSettings& heartbeat);
  ~DdsSolverLink() override;
  transport::Kinematics solveStructure(const Step& step, const std::vector<transport::BodyLoads>& loads) override;
  transport::Loads solveFluid(const Step& step, const std::vector<transport::BodyKinematics>& kinematics) override;
  /// Sends both commands at once; the fluid takes the structure's kinematics straight from its topic.
  std::pair<transport::Kinematics, transport::Loads> solveStructureThenFluid(
      const Step& step, const std::vector<transport::BodyLoads>& loads) override;
  /// Records progress only: the solvers accept a window on the next Advance or on Stop.
  void accept(const Step& step) override;
  void stop(const Step& step) override;
  /// Tells the solvers that the coupler failed (they stop at once).
  void reportFailure(const std::string& error);

private:
  transport::Command command(const Step& step, transport::Role target, transport::Action action) const;

  std::string runId_;
  std::unique_ptr<transport::Participant> participant_;
  std::unique_ptr<transport::PeerMonitor> monitor_;
  std::unique_ptr<transport::Writer<transport::Command>> commands_;
  std::unique_ptr<transport::Reader<transport::Kinematics>> kinematics_;
  std::unique_ptr<transport::Reader<transport::Loads>> loads_;
};

} // namespace fsi::coupler
