#pragma once
/// \file PeerMonitor.hpp
/// Heartbeats: publishes this process's Status periodically and watches the other processes',
/// so that a failed or silent peer is noticed within a timeout.

#include "common/Error.hpp"
#include "common/transport/Participant.hpp"
#include "common/transport/SampleCheck.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace fsi::transport {

/// Timing of heartbeats and of the checks made on peers.
struct HeartbeatSettings {
  std::chrono::milliseconds period{200};      ///< interval between heartbeats
  std::chrono::milliseconds timeout{3000};    ///< silence after which a peer counts as lost
  std::chrono::milliseconds startup{30000};   ///< time a peer may take to send its first heartbeat
};

/// Publishes this process's heartbeat on a background thread and tracks the peers' ones. When a
/// peer has failed or gone silent and this process is still running 2 s later (its main thread,
/// which checks the peers every 50 ms while it waits, stuck in a solve that does not return), the
/// thread ends the process with exit status 1 after logging why.
class PeerMonitor {
public:
  /// Starts heartbeats of `self` in `participant` (borrowed; must outlive this) and watches `peers`.
  PeerMonitor(Participant& participant, transport::Role self, std::vector<transport::Role> peers,
              HeartbeatSettings settings);
  /// Stops the heartbeat thread.
  ~PeerMonitor();
  PeerMonitor(const PeerMonitor&) = delete;
  PeerMonitor& operator=(const PeerMonitor&) = delete;

  /// Sets the state reported from now on and publishes it at once.
  void report(State state, std::uint32_t window = 0, std::uint32_t iteration = 0, const std::string& error = "");
  /// Throws fsi::Error when a peer has failed, has been silent longer than the timeout,
  /// or has not appeared within the start-up time. `finishedIsError`: a peer that finished counts as lost.
  void check(bool finishedIsError = true) const;
  /// Last state heard from a peer (Starting if never heard).
  State peerState(transport::Role peer) const;
  /// A peer's long operations, as its last heartbeat gave them.
  struct Activity {
    std::string what;      ///< the long operation under way, "" when none is
    double seconds = 0.0;  ///< the peer's total time in long operations [s]
    double current = 0.0;  ///< how long the one under way has lasted, as seen here [s]
  };
  /// The last long-operation report heard from a peer.
  Activity peerActivity(transport::Role peer) const;
  /// Waits until every peer reports at least `state` (in Starting < Ready < Running < Finished order),
  /// calling check() meanwhile; a Failed peer throws.
  void waitForPeers(State state) const;
  /// The settings in use.
  const HeartbeatSettings& settings() const { return settings_; }

private:
  struct Peer {
    bool seen = false;
    State state = State::Starting;
    std::string error;
    std::chrono::steady_clock::time_point lastSeen;
    std::string activity;
    double activitySeconds = 0.0;
    double activityElapsed = 0.0; ///< as of lastSeen
  };
  void run();
  void publish();
  /// What check() would throw ("" when all is well); a peer not seen yet counts as well.
  std::string problem() const;

  Participant& participant_;
  transport::Role self_;
  HeartbeatSettings settings_;
  Writer<Status> writer_;
  Reader<Status> reader_;
  mutable std::mutex mutex_;
  std::mutex publishMutex_; ///< one publication at a time, so that a newer status is not overtaken
  Status status_;
  std::map<transport::Role, Peer> peers_;
  std::chrono::steady_clock::time_point started_;
  RejectionLog foreign_{"Status sample"};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// A time by which an awaited sample must have arrived, and what to say when it has not. When a
/// peer is named, the time its heartbeat reports in long operations (remeshing) after the wait
/// began moves the deadline later, and one long operation may last up to `longOperationLimit`.
struct Deadline {
  std::chrono::steady_clock::time_point at = std::chrono::steady_clock::time_point::max(); ///< none by default
  std::function<std::string(double moved)> message; ///< the error text once `at`, moved by `moved` s, has passed
  std::optional<transport::Role> peer;  ///< whose long operations do not count (none by default)
  double peerSecondsAtStart = 0.0;      ///< that peer's long-operation total when the wait began [s]
  double longOperationLimit = std::numeric_limits<double>::infinity(); ///< [s], [watchdog] long_operation_timeout
  std::string step;                     ///< the awaited step, for the messages ("window 5 iteration 0")
};

/// Throws fsi::Error when `deadline` has passed, its peer's long operations counted out, or when
/// the peer's long operation under way has lasted longer than the deadline's limit.
void checkDeadline(const Deadline& deadline, const PeerMonitor& monitor);

/// Takes samples from `reader` until `judge(sample)` accepts one, checking the peers (and the
/// deadline) whenever nothing arrives for a short while. Samples judged Skip are dropped
/// silently, samples judged Reject are dropped and recorded in `rejections` with their reason.
template <class T, class Judge>
T receive(Reader<T>& reader, const PeerMonitor& monitor, Judge&& judge, RejectionLog& rejections,
          const Deadline& deadline = {}) {
  T sample;
  for (;;) {
    if (reader.take(sample, std::chrono::milliseconds(50))) {
      const Verdict v = judge(sample);
      if (v.kind == Verdict::Kind::Accept) return sample;
      if (v.kind == Verdict::Kind::Reject) rejections.reject(v.reason);
      continue;
    }
    monitor.check();
    checkDeadline(deadline, monitor);
  }
}

} // namespace fsi::transport
