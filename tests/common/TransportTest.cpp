#include "common/transport/Participant.hpp"
#include "common/transport/PeerMonitor.hpp"

#include "common/Error.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

using namespace fsi::transport;
using namespace std::chrono_literals;

namespace {
std::string uniqueRun(const char* tag) { return std::string(tag) + "-" + std::to_string(::getpid()); }
} // namespace

TEST(Transport, UsesTheLoopbackConfiguration) {
  ::unsetenv("CYCLONEDDS_URI");
  useLoopbackConfigUnlessSet();
  const std::string uri = std::getenv("CYCLONEDDS_URI");
  EXPECT_NE(uri.find("cyclonedds-loopback.xml"), std::string::npos);
}

TEST(Transport, CommandRoundTripKeepsEveryField) {
  Participant p(uniqueRun("roundtrip"));
  Writer<Command> w(p, topics::command);
  Reader<Command> r(p, topics::command);
  Command c;
  c.header = {p.runId(), 7, 3};
  c.target = fsi::transport::Role::Structure;
  c.action = Action::Repeat;
  c.t = 0.25;
  c.dt = 2e-5;
  c.loads = {{"left", 1e-5, -2e-7, {1.0, 2.0, 3.0}}, {"right", 3e-5, 0.0, {0, 0, 0}}};
  c.kinematics = {{"left", 0.5, 1.5, -3.0, true}};
  w.write(c);
  Command got;
  ASSERT_TRUE(r.take(got, 2s));
  EXPECT_TRUE(got.header.sameStep(c.header));
  EXPECT_EQ(got.target, c.target);
  EXPECT_EQ(got.action, c.action);
  EXPECT_EQ(got.t, c.t);
  EXPECT_EQ(got.dt, c.dt);
  ASSERT_EQ(got.loads.size(), 2u);
  EXPECT_EQ(got.loads[1].body, "right");
  EXPECT_EQ(got.loads[0].momentViscous, -2e-7);
  EXPECT_EQ(got.loads[0].force[2], 3.0);
  ASSERT_EQ(got.kinematics.size(), 1u);
  EXPECT_TRUE(got.kinematics[0].atStop);
  EXPECT_EQ(got.kinematics[0].alpha, -3.0);
  EXPECT_FALSE(r.take(got, 50ms)) << "a sample was read twice";
}

TEST(Transport, RunsInDifferentPartitionsDoNotSeeEachOther) {
  Participant a(uniqueRun("run-a")), b(uniqueRun("run-b"));
  Writer<Loads> wa(a, topics::loads);
  Reader<Loads> rb(b, topics::loads);
  Reader<Loads> ra(a, topics::loads);
  Loads l;
  l.header = {a.runId(), 1, 0};
  wa.write(l);
  Loads got;
  ASSERT_TRUE(ra.take(got, 2s)); // same run: delivered
  EXPECT_FALSE(rb.take(got, 300ms)) << "a sample crossed from one run to another";
}

TEST(Transport, LateReaderStillGetsTheSample) {
  Participant p(uniqueRun("late"));
  Writer<Kinematics> w(p, topics::kinematics);
  Kinematics k;
  k.header = {p.runId(), 0, 0};
  k.bodies = {{"disc", 0.1, 0.2, 0.3, false}};
  w.write(k);
  Reader<Kinematics> r(p, topics::kinematics); // created after the write
  Kinematics got;
  ASSERT_TRUE(r.take(got, 2s));
  EXPECT_EQ(got.bodies.at(0).omega, 0.2);
}

// The coupler writes the structure's and the fluid's command back to back; a solver whose reader
// matches the writer only after both (discovery is asynchronous) must still get its own.
TEST(Transport, LateReaderGetsEveryEarlierCommand) {
  Participant p(uniqueRun("late-commands"));
  Writer<Command> w(p, topics::command);
  for (Role target : {Role::Structure, Role::Fluid}) {
    Command c;
    c.header = {p.runId(), 0, 0};
    c.target = target;
    c.action = Action::Advance;
    w.write(c);
  }
  Reader<Command> r(p, topics::command); // created after both writes
  std::vector<Role> got;
  for (Command c; r.take(c, 500ms);) got.push_back(c.target);
  EXPECT_EQ(got, (std::vector<Role>{Role::Structure, Role::Fluid}));
}

TEST(Transport, SilentPeerIsReportedAfterTheTimeout) {
  const std::string run = uniqueRun("silent");
  Participant p(run);
  HeartbeatSettings hb{50ms, 400ms, 400ms};
  PeerMonitor monitor(p, fsi::transport::Role::Coupler, {fsi::transport::Role::Fluid}, hb);
  {
    Participant q(run);
    PeerMonitor fluid(q, fsi::transport::Role::Fluid, {}, hb);
    fluid.report(State::Ready);
    monitor.waitForPeers(State::Ready);
    EXPECT_NO_THROW(monitor.check());
  } // the fluid goes silent
  std::this_thread::sleep_for(700ms);
  try {
    monitor.check();
    FAIL() << "a silent peer went unnoticed";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("lost contact with fsi-fluid"), std::string::npos) << e.what();
  }
}

TEST(Transport, FailedPeerReportsItsReason) {
  const std::string run = uniqueRun("failed");
  Participant p(run), q(run);
  HeartbeatSettings hb{50ms, 2000ms, 2000ms};
  PeerMonitor monitor(p, fsi::transport::Role::Coupler, {fsi::transport::Role::Structure}, hb);
  PeerMonitor structure(q, fsi::transport::Role::Structure, {}, hb);
  structure.report(State::Failed, 0, 0, "inertia must be > 0");
  std::this_thread::sleep_for(300ms);
  try {
    monitor.check();
    FAIL() << "a failed peer went unnoticed";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("fsi-structure failed: inertia must be > 0"), std::string::npos) << e.what();
  }
}
