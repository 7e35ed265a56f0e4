#pragma once
/// \file PeerMonitor.hpp
/// Heartbeats: publishes this process's Status periodically and watches the other processes',
/// so that a failed or silent peer is noticed within a timeout.

#include "common/transport/Participant.hpp"

#include <atomic>
#include <chrono>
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

/// Publishes this process's heartbeat on a background thread and tracks the peers' ones.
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
  };
  void run();
  void publish();

  Participant& participant_;
  transport::Role self_;
  HeartbeatSettings settings_;
  Writer<Status> writer_;
  Reader<Status> reader_;
  mutable std::mutex mutex_;
  Status status_;
  std::map<transport::Role, Peer> peers_;
  std::chrono::steady_clock::time_point started_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// Takes samples from `reader` until `accept(sample)` is true, checking the peers whenever
/// nothing arrives for a short while. Samples for which accept is false are dropped.
template <class T, class Accept>
T receive(Reader<T>& reader, const PeerMonitor& monitor, Accept&& accept) {
  T sample;
  for (;;) {
    if (reader.take(sample, std::chrono::milliseconds(50))) {
      if (accept(sample)) return sample;
      continue;
    }
    monitor.check();
  }
}

} // namespace fsi::transport
