// Validation of received samples: run, bodies, finite values and step, and the solver side's
// check of the order of the coupler's commands.
#include "common/app/SolverSession.hpp"
#include "common/transport/SampleCheck.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace fsi;
using namespace fsi::transport;

namespace {
const std::vector<std::string> bodies{"left", "right"};
const double notANumber = std::numeric_limits<double>::quiet_NaN();

std::vector<BodyKinematics> kinematics() { return {{"left", 0.5, 1.0, 2.0, false}, {"right", 0.5, 1.0, 2.0, false}}; }
std::vector<BodyLoads> loads() { return {{"left", 1e-5, 0.0, {0, 0, 1}}, {"right", 1e-5, 0.0, {0, 0, 1}}}; }
} // namespace

TEST(SampleCheck, KinematicsAndLoadsContent) {
  EXPECT_EQ(kinematicsProblem(kinematics(), bodies), "");
  auto k = kinematics();
  k.pop_back();
  EXPECT_NE(kinematicsProblem(k, bodies).find("1 bodies [\"left\"], the run has 2"), std::string::npos);
  k = kinematics();
  k[1].body = "disc";
  EXPECT_NE(kinematicsProblem(k, bodies).find("do not match"), std::string::npos);
  k = kinematics();
  k[0].omega = notANumber;
  EXPECT_NE(kinematicsProblem(k, bodies).find("not finite"), std::string::npos);
  auto l = loads();
  l[1].force[2] = std::numeric_limits<double>::infinity();
  EXPECT_NE(loadsProblem(l, bodies, false).find("not finite"), std::string::npos);
  EXPECT_EQ(loadsProblem({}, bodies, true), "");
  EXPECT_NE(loadsProblem({}, bodies, false), "");
  Loads m;
  m.bodies = loads();
  m.flowRate = notANumber;
  EXPECT_NE(loadsMessageProblem(m, bodies).find("flow rate"), std::string::npos);
}

TEST(SampleCheck, LongOperationTimesMustBeFiniteAndConsistent) {
  const std::vector<std::string> bodies{"left", "right"};
  Loads l;
  l.bodies = loads();
  EXPECT_EQ(loadsMessageProblem(l, bodies), "");
  l.longOperationSeconds = -1.0;
  EXPECT_NE(loadsMessageProblem(l, bodies).find("long-operation time"), std::string::npos);
  Kinematics k;
  k.bodies = kinematics();
  k.longOperationSeconds = std::numeric_limits<double>::infinity();
  EXPECT_NE(kinematicsMessageProblem(k, bodies).find("long-operation time"), std::string::npos);
  k.longOperationSeconds = 12.5;
  EXPECT_EQ(kinematicsMessageProblem(k, bodies), "");
  Status s;
  s.activitySeconds = 4.0;
  s.activityElapsed = 3.0;
  EXPECT_EQ(statusProblem(s), "");
  s.activityElapsed = 5.0; // longer than the total
  EXPECT_NE(statusProblem(s), "");
  s.activitySeconds = notANumber;
  EXPECT_NE(statusProblem(s), "");
}

TEST(SampleCheck, AnswersOfAnotherRunOrStepAreRejected) {
  const Header awaited{"run", 5, 2};
  EXPECT_EQ(judgeAnswer({"run", 5, 2}, awaited, "").kind, Verdict::Kind::Accept);
  const auto other = judgeAnswer({"intruder", 5, 2}, awaited, "");
  EXPECT_EQ(other.kind, Verdict::Kind::Reject);
  EXPECT_NE(other.reason.find("another run"), std::string::npos);
  EXPECT_NE(judgeAnswer({"run", 5, 1}, awaited, "").reason.find("already done"), std::string::npos);
  EXPECT_NE(judgeAnswer({"run", 6, 0}, awaited, "").reason.find("later step"), std::string::npos);
  EXPECT_EQ(judgeAnswer({"run", 5, 2}, awaited, "bad bodies").reason, "bad bodies");
}

TEST(SampleCheck, SolverRefusesCommandsOutOfOrderOrWithBadContent) {
  common::SessionSettings s;
  s.self = Role::Structure;
  s.runId = "run";
  s.run.dt = 1e-4;
  s.run.end = 1e-3; // 10 windows
  s.bodies = bodies;
  common::CommandCheck check(s);
  auto cmd = [&](Action a, std::uint32_t w, std::uint32_t i) {
    Command c;
    c.header = {"run", w, i};
    c.target = Role::Structure;
    c.action = a;
    c.t = w * 1e-4;
    c.dt = 1e-4;
    c.loads = w == 0 ? std::vector<BodyLoads>{} : loads();
    return c;
  };
  EXPECT_EQ(check.judge(cmd(Action::Advance, 0, 0)).kind, Verdict::Kind::Accept);
  EXPECT_NE(check.judge(cmd(Action::Advance, 1, 0)).reason.find("out of order"), std::string::npos);
  EXPECT_NE(check.judge(cmd(Action::Repeat, 0, 1)).reason.find("out of order"), std::string::npos);
  check.done(cmd(Action::Advance, 0, 0));
  EXPECT_EQ(check.judge(cmd(Action::Repeat, 0, 1)).kind, Verdict::Kind::Accept);
  EXPECT_EQ(check.judge(cmd(Action::Repeat, 0, 3)).kind, Verdict::Kind::Accept); // numbers may be skipped
  check.done(cmd(Action::Repeat, 0, 3));
  EXPECT_NE(check.judge(cmd(Action::Repeat, 0, 2)).reason.find("expected repeat of window 0 after iteration 3"),
            std::string::npos);
  EXPECT_NE(check.judge(cmd(Action::Repeat, 0, 3)).reason.find("out of order"), std::string::npos);
  EXPECT_EQ(check.judge(cmd(Action::Advance, 1, 0)).kind, Verdict::Kind::Accept);
  EXPECT_EQ(check.judge(cmd(Action::Checkpoint, 0, 0)).kind, Verdict::Kind::Accept);
  EXPECT_NE(check.judge(cmd(Action::Stop, 1, 0)).reason.find("out of order"), std::string::npos);
  // another solver's command is skipped silently, another run's refused
  auto fluid = cmd(Action::Advance, 1, 0);
  fluid.target = Role::Fluid;
  EXPECT_EQ(check.judge(fluid).kind, Verdict::Kind::Skip);
  auto foreign = cmd(Action::Advance, 1, 0);
  foreign.header.runId = "other";
  EXPECT_NE(check.judge(foreign).reason.find("another run"), std::string::npos);
  // content: the window's time, the bodies and finite loads
  auto late = cmd(Action::Advance, 1, 0);
  late.t = 7.0;
  EXPECT_NE(check.judge(late).reason.find("do not fit window 1"), std::string::npos);
  auto nanLoad = cmd(Action::Advance, 1, 0);
  nanLoad.loads[0].momentPressure = notANumber;
  EXPECT_NE(check.judge(nanLoad).reason.find("not finite"), std::string::npos);
  auto noLoads = cmd(Action::Advance, 1, 0);
  noLoads.loads.clear();
  EXPECT_NE(check.judge(noLoads).reason.find("0 bodies"), std::string::npos);
  auto badAction = cmd(Action::Advance, 1, 0);
  badAction.action = static_cast<Action>(9);
  EXPECT_NE(check.judge(badAction).reason.find("unknown action"), std::string::npos);
}
