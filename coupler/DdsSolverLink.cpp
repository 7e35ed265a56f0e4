#include "coupler/DdsSolverLink.hpp"

#include "common/Log.hpp"

#include <algorithm>

namespace fsi::coupler {

using namespace transport;
using Clock = std::chrono::steady_clock;

namespace {
/// Windows whose answer times set the automatic watchdog timeout.
constexpr int calibrationWindows = 10;
} // namespace

DdsSolverLink::DdsSolverLink(const std::string& runId, const HeartbeatSettings& heartbeat,
                             std::vector<std::string> bodies, const common::WatchdogSettings& watchdog)
    : runId_(runId), bodies_(std::move(bodies)), watchdog_(watchdog),
      participant_(std::make_unique<transport::Participant>(runId)) {
  monitor_ = std::make_unique<PeerMonitor>(*participant_, transport::Role::Coupler,
                                           std::vector{transport::Role::Fluid, transport::Role::Structure},
                                           heartbeat);
  commands_ = std::make_unique<Writer<Command>>(*participant_, topics::command);
  kinematics_ = std::make_unique<Reader<Kinematics>>(*participant_, topics::kinematics);
  loads_ = std::make_unique<Reader<Loads>>(*participant_, topics::loads);
  reports_ = std::make_unique<Reader<CheckpointReport>>(*participant_, topics::checkpoint);
  monitor_->report(State::Ready);
  monitor_->waitForPeers(State::Ready);
  monitor_->report(State::Running);
  common::logInfo("fsi-fluid and fsi-structure are ready");
}

DdsSolverLink::~DdsSolverLink() = default;

double DdsSolverLink::answerTimeout() const {
  if (watchdog_.timeout > 0) return watchdog_.timeout;
  if (windowsMeasured_ == 0) return 10.0 * watchdog_.minTimeout; // nothing measured yet: the first window
  return std::max(watchdog_.minTimeout, watchdog_.factor * longestAnswer_);
}

Deadline DdsSolverLink::deadline(const std::string& who, const Header& h, Clock::time_point sent,
                                 std::optional<transport::Role> peer) const {
  const double seconds = answerTimeout();
  Deadline d;
  d.peer = peer;
  if (peer) d.peerSecondsAtStart = longOperationTotal_.at(*peer);
  d.longOperationLimit = watchdog_.longOperationTimeout;
  d.step = stepText(h);
  d.at = sent + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  const bool automatic = watchdog_.timeout <= 0;
  d.message = [=, this](double moved) {
    return common::concat(who, " has not answered ", stepText(h), " within ", seconds,
                          " s ([watchdog] timeout",
                          automatic ? common::concat(", automatic: ", watchdog_.factor, " x the longest answer of the "
                                                     "first windows, ", longestAnswer_, " s, at least min_timeout = ",
                                                     watchdog_.minTimeout, " s")
                                    : std::string(),
                          "): it is alive (its heartbeat arrives) but its solve does not return",
                          moved > 0 ? common::concat(" (the deadline moved by ", moved, " s of long operations)")
                                    : std::string(),
                          "; the run stops");
  };
  return d;
}

void DdsSolverLink::answered(Clock::time_point sent, const Deadline& deadline, double longOperationTotal) {
  const double inLongOperations = std::max(0.0, longOperationTotal - deadline.peerSecondsAtStart);
  if (deadline.peer) longOperationTotal_[*deadline.peer] = std::max(longOperationTotal_[*deadline.peer], longOperationTotal);
  if (windowsMeasured_ < calibrationWindows)
    longestAnswer_ =
        std::max(longestAnswer_, std::chrono::duration<double>(Clock::now() - sent).count() - inLongOperations);
}

Command DdsSolverLink::command(const Step& step, transport::Role target, Action action) const {
  Command c;
  c.header = Header{runId_, step.window, step.iteration};
  c.target = target;
  c.action = action;
  c.t = step.t;
  c.dt = step.dt;
  return c;
}

Deadline DdsSolverLink::structureDeadline(const Header& h, Clock::time_point sent) const {
  return deadline(processName(Role::Structure), h, sent, Role::Structure);
}

Deadline DdsSolverLink::fluidDeadline(const Header& h, Clock::time_point sent) const {
  return deadline(processName(Role::Fluid), h, sent, Role::Fluid);
}

Kinematics DdsSolverLink::awaitKinematics(const Header& h, Clock::time_point sent, const Deadline& d) {
  auto k = receive(
      *kinematics_, *monitor_,
      [&](const Kinematics& x) { return judgeAnswer(x.header, h, kinematicsMessageProblem(x, bodies_)); },
      rejectedKinematics_, d);
  answered(sent, d, k.longOperationSeconds);
  return k;
}

Loads DdsSolverLink::awaitLoads(const Header& h, Clock::time_point sent, const Deadline& d) {
  auto l = receive(
      *loads_, *monitor_, [&](const Loads& x) { return judgeAnswer(x.header, h, loadsMessageProblem(x, bodies_)); },
      rejectedLoads_, d);
  answered(sent, d, l.longOperationSeconds);
  return l;
}

Kinematics DdsSolverLink::solveStructure(const Step& step, const std::vector<BodyLoads>& loads) {
  Command c = command(step, transport::Role::Structure, step.action);
  c.loads = loads;
  const auto sent = Clock::now();
  commands_->write(c);
  return awaitKinematics(c.header, sent, structureDeadline(c.header, sent));
}

Loads DdsSolverLink::solveFluid(const Step& step, const std::vector<BodyKinematics>& kinematics) {
  Command c = command(step, transport::Role::Fluid, step.action);
  c.kinematics = kinematics;
  const auto sent = Clock::now();
  commands_->write(c);
  return awaitLoads(c.header, sent, fluidDeadline(c.header, sent));
}

std::pair<Kinematics, Loads> DdsSolverLink::solveStructureThenFluid(const Step& step,
                                                                    const std::vector<BodyLoads>& loads) {
  Command s = command(step, transport::Role::Structure, step.action);
  s.loads = loads;
  Command f = command(step, transport::Role::Fluid, step.action);
  f.kinematicsFromStructure = true;
  const auto sent = Clock::now();
  commands_->write(s);
  commands_->write(f);
  const Deadline ds = structureDeadline(s.header, sent), df = fluidDeadline(f.header, sent);
  auto k = awaitKinematics(s.header, sent, ds);
  auto l = awaitLoads(f.header, sent, df);
  return {std::move(k), std::move(l)};
}

void DdsSolverLink::accept(const Step& step) {
  // The solvers take the next window's Advance (or Stop) as the acceptance of this one:
  // no message is needed here, which saves two samples per window.
  monitor_->report(State::Running, step.window, step.iteration);
  if (windowsMeasured_ < calibrationWindows) ++windowsMeasured_;
}

std::vector<common::CheckpointFile> DdsSolverLink::checkpoint(const Step& step, const std::filesystem::path&) {
  const auto sent = Clock::now();
  Command s = command(step, transport::Role::Structure, Action::Checkpoint);
  Command f = command(step, transport::Role::Fluid, Action::Checkpoint);
  commands_->write(s);
  commands_->write(f);
  std::vector<common::CheckpointFile> files;
  std::vector<std::string> errors;
  bool fromFluid = false, fromStructure = false;
  for (int answers = 0; answers < 2; ++answers) {
    const std::string awaited = fromFluid       ? processName(Role::Structure)
                                : fromStructure ? processName(Role::Fluid)
                                                : std::string("fsi-fluid (and fsi-structure)");
    const CheckpointReport r = receive(
        *reports_, *monitor_,
        [&](const CheckpointReport& x) {
          const bool wanted = (x.sender == Role::Fluid && !fromFluid) || (x.sender == Role::Structure && !fromStructure);
          if (x.header.runId == runId_ && !wanted)
            return Verdict::reject(common::concat("a second report from ", processName(x.sender)));
          return judgeAnswer(x.header, s.header, "");
        },
        rejectedReports_, deadline(awaited + " (writing its checkpoint part)", s.header, sent));
    (r.sender == Role::Fluid ? fromFluid : fromStructure) = true;
    if (!r.error.empty()) errors.push_back(common::concat(processName(r.sender), ": ", r.error));
    else files.push_back(common::CheckpointFile{r.file, r.bytes, r.crc});
  }
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "; ") + e;
    throw CheckpointFailure(all);
  }
  return files;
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
