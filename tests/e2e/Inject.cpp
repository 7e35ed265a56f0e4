/// \file Inject.cpp
/// fsi-test-inject: a foreign participant for the fault tests. It joins the DDS partition of a run
/// and publishes invalid or hostile samples of one kind, again and again for a while:
///   fsi-test-inject --run-id ID --kind KIND[,KIND...] [--seconds S] [--period MS]
/// Kinds (each names the topic, the addressee and what is wrong):
///   loads-foreign-run, loads-later-step, loads-bodies, loads-nan, loads-flow-inf      (to the coupler)
///   kinematics-foreign-run, kinematics-later-step, kinematics-bodies, kinematics-nan  (to the coupler and the fluid)
///   structure-foreign-run, structure-out-of-order, structure-bodies, structure-nan, structure-dt
///                                                                                      (commands to the structure)
/// (An action or addressee outside the IDL enums cannot be sent: Cyclone refuses to serialise it,
/// and drops such a sample on receipt.)
///   fluid-foreign-run, fluid-out-of-order, fluid-bodies, fluid-nan, fluid-coupler-target (commands to the fluid)
///   report-foreign-run, report-later-step                                             (checkpoint reports to the coupler)
///   status-failed     a Status of fsi-fluid saying it failed: accepted by a run without DDS Security
///   loads-awaited     Loads with a large moment for every window (iteration 0), one window per
///                     sample: one arriving while awaited is accepted by a run without DDS Security
/// Prints "matched N" (most readers matched by one of its writers) at the end.

#include "common/Error.hpp"
#include "common/transport/Participant.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

using namespace fsi;
using namespace fsi::transport;

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<BodyLoads> loads() { return {{"left", 1e-5, 0.0, {0, 0, 1}}, {"right", 1e-5, 0.0, {0, 0, 1}}}; }
std::vector<BodyKinematics> kinematics() { return {{"left", 0.5, 1.0, 2.0, false}, {"right", 0.5, 1.0, 2.0, false}}; }

/// Writes one sample of its kind per call (the call's count given) and returns the readers matched.
using Sender = std::function<int(long)>;

template <class T> Sender publish(Participant& p, const char* topic, std::function<T(long)> make) {
  auto w = std::make_shared<Writer<T>>(p, topic);
  return [w, make](long k) {
    w->write(make(k));
    return w->matchedReaders();
  };
}

Command command(Role target, Header h, Action a, double t, double dt, std::vector<BodyLoads> l,
                std::vector<BodyKinematics> k) {
  Command c;
  c.header = h;
  c.target = target;
  c.action = a;
  c.t = t;
  c.dt = dt;
  c.loads = std::move(l);
  c.kinematics = std::move(k);
  return c;
}

/// The sender of one kind of sample (see the file comment).
Sender senderOf(Participant& p, const std::string& runId, const std::string& kind) {
  const Header future{runId, 1000000, 0}, foreign{"intruder-run", 5, 0}, stale{runId, 0, 0};
  auto nanLoads = loads();
  nanLoads[0].momentPressure = nan;
  auto nanKinematics = kinematics();
  nanKinematics[1].alpha = nan;
  const std::vector<BodyLoads> oneLoad{loads()[0]};
  const std::vector<BodyKinematics> disc{{"disc", 0.5, 0, 0, false}};
  auto constant = [](auto sample) { return [sample](long) { return sample; }; };
  auto loadsOf = [&](Header h, std::vector<BodyLoads> b, double flow) {
    return publish<Loads>(p, topics::loads, constant(Loads{h, std::move(b), flow, 0.0, 0.0, ""}));
  };
  auto kinematicsOf = [&](Header h, std::vector<BodyKinematics> b) {
    return publish<Kinematics>(p, topics::kinematics, constant(Kinematics{h, std::move(b), 0.0}));
  };
  auto commandOf = [&](Command c) { return publish<Command>(p, topics::command, constant(c)); };
  auto reportOf = [&](Header h) {
    return publish<CheckpointReport>(p, topics::checkpoint, constant(CheckpointReport{h, Role::Fluid, "fluid.ckpt", 1, 2, ""}));
  };
  const double inf = std::numeric_limits<double>::infinity();
  if (kind == "loads-foreign-run") return loadsOf(foreign, loads(), 0);
  if (kind == "loads-later-step") return loadsOf(future, loads(), 0);
  if (kind == "loads-bodies") return loadsOf(future, oneLoad, 0);
  if (kind == "loads-nan") return loadsOf(future, nanLoads, 0);
  if (kind == "loads-flow-inf") return loadsOf(future, loads(), inf);
  if (kind == "kinematics-foreign-run") return kinematicsOf(foreign, kinematics());
  if (kind == "kinematics-later-step") return kinematicsOf(future, kinematics());
  if (kind == "kinematics-bodies") return kinematicsOf(future, disc);
  if (kind == "kinematics-nan") return kinematicsOf(stale, nanKinematics);
  if (kind == "structure-foreign-run") return commandOf(command(Role::Structure, foreign, Action::Advance, 1e-4, 2e-5, loads(), {}));
  if (kind == "structure-out-of-order") return commandOf(command(Role::Structure, future, Action::Advance, 20.0, 2e-5, loads(), {}));
  if (kind == "structure-bodies") return commandOf(command(Role::Structure, stale, Action::Advance, 0, 2e-5, oneLoad, {}));
  if (kind == "structure-nan") return commandOf(command(Role::Structure, stale, Action::Advance, 0, 2e-5, nanLoads, {}));
  if (kind == "structure-dt") return commandOf(command(Role::Structure, stale, Action::Advance, 0, 1.0, loads(), {}));
  if (kind == "fluid-foreign-run") return commandOf(command(Role::Fluid, foreign, Action::Advance, 1e-4, 2e-5, {}, kinematics()));
  if (kind == "fluid-out-of-order") return commandOf(command(Role::Fluid, stale, Action::Repeat, 0, 2e-5, {}, kinematics()));
  if (kind == "fluid-bodies") return commandOf(command(Role::Fluid, stale, Action::Advance, 0, 2e-5, {}, disc));
  if (kind == "fluid-nan") return commandOf(command(Role::Fluid, stale, Action::Advance, 0, 2e-5, {}, nanKinematics));
  if (kind == "fluid-coupler-target") return commandOf(command(Role::Coupler, stale, Action::Stop, 0, 0, {}, {}));
  if (kind == "report-foreign-run") return reportOf(foreign);
  if (kind == "report-later-step") return reportOf(future);
  if (kind == "status-failed")
    return publish<Status>(p, topics::status, constant(Status{Role::Fluid, runId, State::Failed, 0, 0, "injected failure", "", 0.0, 0.0}));
  if (kind == "loads-awaited")
    return publish<Loads>(p, topics::loads, [runId](long k) {
      auto l = loads();
      l[0].momentPressure = l[1].momentPressure = 3e-3;
      return Loads{{runId, static_cast<std::uint32_t>(k % 20000), 0}, l, 0.0, 0.0, 0.0, ""};
    });
  throw Error("fsi-test-inject: unknown kind " + kind);
}

int inject(int argc, char** argv) {
  std::string runId, kinds;
  double seconds = 2.0;
  int period = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--run-id") runId = v;
    else if (a == "--kind") kinds = v;
    else if (a == "--seconds") seconds = std::atof(v.c_str());
    else if (a == "--period") period = std::atoi(v.c_str());
    else throw Error("fsi-test-inject: unknown option " + a);
  }
  FSI_CHECK(!runId.empty() && !kinds.empty(),
            "usage: fsi-test-inject --run-id ID --kind KIND[,KIND...] [--seconds S] [--period MS]");
  Participant p(runId);
  std::vector<Sender> senders;
  std::istringstream list(kinds);
  std::string kind;
  while (std::getline(list, kind, ',')) senders.push_back(senderOf(p, runId, kind));
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int matched = 0;
  for (long n = 0; std::chrono::steady_clock::now() < end; ++n) {
    for (auto& send : senders) matched = std::max(matched, send(n));
    std::this_thread::sleep_for(std::chrono::milliseconds(period));
  }
  std::printf("matched %d\n", matched);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return inject(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsi-test-inject: %s\n", e.what());
    return 1;
  }
}
