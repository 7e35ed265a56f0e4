#include "common/transport/PeerMonitor.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/LongOperation.hpp"

#include <algorithm>

#include <cstdlib>

namespace fsi::transport {

namespace {
const char* stateName(State s) {
  switch (s) {
  case State::Starting: return "starting";
  case State::Ready: return "ready";
  case State::Running: return "running";
  case State::Finished: return "finished";
  case State::Failed: return "failed";
  }
  return "?";
}
} // namespace

PeerMonitor::PeerMonitor(Participant& participant, transport::Role self,
                         std::vector<transport::Role> peers, HeartbeatSettings settings)
    : participant_(participant), self_(self), settings_(settings), writer_(participant, topics::status),
      reader_(participant, topics::status), started_(std::chrono::steady_clock::now()) {
  status_.sender = self;
  status_.runId = participant.runId();
  for (auto p : peers) peers_[p] = Peer{};
  publish();
  thread_ = std::thread([this] { run(); });
}

PeerMonitor::~PeerMonitor() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void PeerMonitor::publish() {
  std::lock_guard publishing(publishMutex_);
  Status copy;
  {
    std::lock_guard lock(mutex_);
    copy = status_;
  }
  const auto activity = common::longOperationStatus();
  copy.activity = activity.what;
  copy.activitySeconds = activity.seconds;
  copy.activityElapsed = activity.current;
  writer_.write(copy);
}

void PeerMonitor::report(State state, std::uint32_t window, std::uint32_t iteration, const std::string& error) {
  {
    std::lock_guard lock(mutex_);
    const bool changed = status_.state != state;
    status_.state = state;
    status_.window = window;
    status_.iteration = iteration;
    status_.error = error;
    if (!changed && state == State::Running) return; // progress only: the next heartbeat carries it
  }
  try {
    publish();
  } catch (const std::exception& e) {
    common::logWarning("cannot publish status: ", e.what());
  }
}

void PeerMonitor::run() {
  auto next = std::chrono::steady_clock::now();
  auto troubleSince = std::chrono::steady_clock::time_point::max();
  while (!stop_) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= next) {
      try {
        publish();
      } catch (const std::exception& e) {
        common::logWarning("cannot publish heartbeat: ", e.what());
      }
      next = now + settings_.period;
      const std::string trouble = problem();
      if (trouble.empty()) {
        troubleSince = std::chrono::steady_clock::time_point::max();
      } else if (troubleSince == std::chrono::steady_clock::time_point::max()) {
        troubleSince = now;
      } else if (now - troubleSince > std::chrono::seconds(2)) {
        common::logError(trouble, "; this process's main thread has not reacted for ",
                         std::chrono::duration<double>(now - troubleSince).count(),
                         " s (a solve that does not return): exiting");
        std::_Exit(1);
      }
    }
    Status s;
    const auto wait = std::min<std::chrono::microseconds>(
        std::chrono::duration_cast<std::chrono::microseconds>(next - std::chrono::steady_clock::now()),
        std::chrono::milliseconds(50));
    if (reader_.take(s, std::max(wait, std::chrono::microseconds(1000)))) {
      if (s.sender == self_) continue;
      if (s.runId != participant_.runId()) {
        foreign_.reject(common::concat("it belongs to another run (\"", s.runId.substr(0, 80), "\")"));
        continue;
      }
      if (const std::string problem = statusProblem(s); !problem.empty()) {
        foreign_.reject(problem);
        continue;
      }
      std::lock_guard lock(mutex_);
      auto it = peers_.find(s.sender);
      if (it == peers_.end()) continue;
      auto& peer = it->second;
      if (!peer.seen) common::logInfo("heard from ", processName(s.sender), " (", stateName(s.state), ")");
      peer.seen = true;
      peer.state = s.state;
      peer.error = s.error;
      peer.lastSeen = std::chrono::steady_clock::now();
      peer.activity = s.activity;
      peer.activitySeconds = std::max(peer.activitySeconds, s.activitySeconds);
      peer.activityElapsed = s.activityElapsed;
    }
  }
}

std::string PeerMonitor::problem() const {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [who, peer] : peers_) {
    if (!peer.seen || peer.state == State::Finished) continue;
    if (peer.state == State::Failed)
      return common::concat(processName(who), " failed: ", peer.error.empty() ? "(no reason given)" : peer.error);
    if (now - peer.lastSeen >= settings_.timeout)
      return common::concat("lost contact with ", processName(who), ": no heartbeat for ",
                            std::chrono::duration<double>(now - peer.lastSeen).count(), " s");
  }
  return "";
}

void PeerMonitor::check(bool finishedIsError) const {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [who, peer] : peers_) {
    const char* name = processName(who);
    if (!peer.seen) {
      FSI_CHECK(now - started_ < settings_.startup, name, " did not start: no heartbeat within ",
                std::chrono::duration<double>(settings_.startup).count(), " s");
      continue;
    }
    FSI_CHECK(peer.state != State::Failed, name, " failed: ", peer.error.empty() ? "(no reason given)" : peer.error);
    if (peer.state == State::Finished) {
      FSI_CHECK(!finishedIsError, name, " stopped before the run ended");
      continue;
    }
    const double silent = std::chrono::duration<double>(now - peer.lastSeen).count();
    FSI_CHECK(now - peer.lastSeen < settings_.timeout, "lost contact with ", name, ": no heartbeat for ", silent,
              " s (timeout ", std::chrono::duration<double>(settings_.timeout).count(), " s)");
  }
}

State PeerMonitor::peerState(transport::Role peer) const {
  std::lock_guard lock(mutex_);
  auto it = peers_.find(peer);
  return it == peers_.end() ? State::Starting : it->second.state;
}

PeerMonitor::Activity PeerMonitor::peerActivity(transport::Role peer) const {
  std::lock_guard lock(mutex_);
  auto it = peers_.find(peer);
  if (it == peers_.end()) return {};
  const Peer& p = it->second;
  const double current =
      p.activity.empty()
          ? 0.0
          : p.activityElapsed + std::chrono::duration<double>(std::chrono::steady_clock::now() - p.lastSeen).count();
  return Activity{p.activity, p.activitySeconds, current};
}

void checkDeadline(const Deadline& deadline, const PeerMonitor& monitor) {
  double moved = 0.0;
  if (deadline.peer) {
    const PeerMonitor::Activity a = monitor.peerActivity(*deadline.peer);
    if (!a.what.empty()) { // the deadline waits for the operation's end, up to its own limit
      FSI_CHECK(a.current <= deadline.longOperationLimit, processName(*deadline.peer), " has been ", a.what, " for ",
                a.current, " s in ", deadline.step, ", longer than [watchdog] long_operation_timeout = ",
                deadline.longOperationLimit, " s: the run stops");
      return;
    }
    // at most a day: a deadline moved further would overflow the clock
    moved = std::clamp(a.seconds - deadline.peerSecondsAtStart, 0.0, 86400.0);
  }
  const auto at = deadline.at == std::chrono::steady_clock::time_point::max()
                      ? deadline.at
                      : deadline.at + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(moved));
  if (std::chrono::steady_clock::now() > at) throw Error(deadline.message(moved));
}

void PeerMonitor::waitForPeers(State state) const {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      bool all = true;
      for (const auto& [who, peer] : peers_) {
        FSI_CHECK(peer.state != State::Failed, processName(who), " failed: ", peer.error);
        if (!peer.seen || static_cast<int>(peer.state) < static_cast<int>(state)) all = false;
      }
      if (all) return;
    }
    check(state != State::Finished);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

} // namespace fsi::transport
