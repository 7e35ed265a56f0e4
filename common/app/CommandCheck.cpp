#include "common/app/CommandCheck.hpp"

#include "common/Error.hpp"

#include <algorithm>
#include <cmath>

namespace fsi::common {

std::string CommandCheck::contentProblem(const transport::Command& c) const {
  using transport::Action;
  if (c.action == Action::Advance || c.action == Action::Repeat) {
    const double expectT = c.header.window * s_.run.dt;
    if (!std::isfinite(c.t) || !std::isfinite(c.dt) || std::abs(c.dt - s_.run.dt) > 1e-9 * s_.run.dt ||
        std::abs(c.t - expectT) > 1e-9 * std::max(s_.run.dt, std::abs(expectT)))
      return concat("t = ", c.t, " s, dt = ", c.dt, " s do not fit window ", c.header.window, " of dt = ", s_.run.dt,
                    " s");
    if (s_.self == transport::Role::Structure) {
      if (!c.kinematics.empty()) return "a command to the structure carries kinematics";
      return transport::loadsProblem(c.loads, s_.bodies, c.header.window == 0);
    }
    if (!c.loads.empty()) return "a command to the fluid carries loads";
    if (c.kinematicsFromStructure)
      return c.kinematics.empty() ? "" : "a command to take the structure's kinematics carries kinematics";
    return transport::kinematicsProblem(c.kinematics, s_.bodies);
  }
  return "";
}

transport::Verdict CommandCheck::judge(const transport::Command& c) const {
  using transport::Action;
  using transport::Verdict;
  if (c.header.runId != s_.runId)
    return Verdict::reject("it belongs to another run (\"" + c.header.runId.substr(0, 80) + "\")");
  if (static_cast<int>(c.target) > static_cast<int>(transport::Role::Structure) ||
      c.target == transport::Role::Coupler)
    return Verdict::reject(concat("its addressee ", static_cast<int>(c.target), " is not a solver"));
  if (c.target != s_.self) return Verdict::skip();
  if (static_cast<int>(c.action) > static_cast<int>(Action::Checkpoint))
    return Verdict::reject(concat("unknown action ", static_cast<int>(c.action)));
  if (auto p = contentProblem(c); !p.empty()) return Verdict::reject(p);
  const std::uint32_t w = c.header.window, i = c.header.iteration;
  const std::uint32_t next = last_ ? last_->window + 1 : s_.firstWindow;
  bool inOrder = false;
  std::string expected;
  switch (c.action) {
  case Action::Advance:
    inOrder = w == next && i == 0;
    expected = concat("advance of window ", next, " iteration 0");
    break;
  case Action::Repeat:
    // later iterations may skip numbers: a retried fluid solve takes one the structure never sees
    inOrder = last_ && w == last_->window && i > last_->iteration &&
              i - last_->iteration <= transport::maxIterationSkip + 1;
    expected = last_ ? concat("repeat of window ", last_->window, " after iteration ", last_->iteration, " (at most ",
                              last_->iteration + transport::maxIterationSkip + 1, ")")
                     : std::string("an advance first");
    break;
  case Action::Accept:
  case Action::Checkpoint:
    inOrder = last_ && w == last_->window;
    expected = last_ ? concat("window ", last_->window) : std::string("a solved window first");
    break;
  case Action::Stop:
    inOrder = w == next && w == s_.run.windows();
    expected = concat("stop at window ", s_.run.windows(), " once window ", s_.run.windows() - 1, " is done");
    break;
  }
  if (!inOrder)
    return Verdict::reject(concat(transport::actionName(c.action), " of ", transport::stepText(c.header),
                                  " is out of order (expected ", expected, ")"));
  return Verdict::accept();
}

} // namespace fsi::common
