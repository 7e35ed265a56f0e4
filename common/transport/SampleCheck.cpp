#include "common/transport/SampleCheck.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"

#include <cctype>
#include <cmath>
#include <tuple>

namespace fsi::transport {

int compareSteps(const Header& a, const Header& b) {
  const auto ka = std::tie(a.window, a.iteration), kb = std::tie(b.window, b.iteration);
  return ka < kb ? -1 : kb < ka ? 1 : 0;
}

std::string stepText(const Header& h) { return common::concat("window ", h.window, " iteration ", h.iteration); }

namespace {
std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) s += ", ";
    s += '"';
    s += n.substr(0, 64);
    s += '"';
  }
  return "[" + s + "]";
}
bool finite(double v) { return std::isfinite(v); }
} // namespace

std::string bodiesProblem(const std::vector<std::string>& names, const std::vector<std::string>& expected) {
  if (names == expected) return "";
  if (names.size() != expected.size())
    return common::concat(names.size(), " bodies ", list(names), ", the run has ", expected.size(), " ",
                          list(expected));
  return common::concat("bodies ", list(names), " do not match the run's ", list(expected));
}

std::string kinematicsProblem(const std::vector<BodyKinematics>& k, const std::vector<std::string>& expected) {
  std::vector<std::string> names;
  for (const auto& b : k) names.push_back(b.body);
  if (auto p = bodiesProblem(names, expected); !p.empty()) return p;
  for (const auto& b : k)
    if (!finite(b.theta) || !finite(b.omega) || !finite(b.alpha))
      return common::concat("body \"", b.body, "\" has a value that is not finite (theta ", b.theta, ", omega ",
                            b.omega, ", alpha ", b.alpha, ")");
  return "";
}

std::string loadsProblem(const std::vector<BodyLoads>& l, const std::vector<std::string>& expected, bool allowEmpty) {
  if (l.empty() && allowEmpty) return "";
  std::vector<std::string> names;
  for (const auto& b : l) names.push_back(b.body);
  if (auto p = bodiesProblem(names, expected); !p.empty()) return p;
  for (const auto& b : l)
    if (!finite(b.momentPressure) || !finite(b.momentViscous) || !finite(b.force[0]) || !finite(b.force[1]) ||
        !finite(b.force[2]))
      return common::concat("the load on body \"", b.body, "\" has a value that is not finite (moments ",
                            b.momentPressure, ", ", b.momentViscous, ")");
  return "";
}

std::string longOperationProblem(double seconds) {
  return finite(seconds) && seconds >= 0.0 && seconds < 1e9
             ? ""
             : common::concat("its long-operation time ", seconds, " s is not a finite non-negative number");
}

std::string kinematicsMessageProblem(const Kinematics& k, const std::vector<std::string>& expected) {
  if (auto p = kinematicsProblem(k.bodies, expected); !p.empty()) return p;
  return longOperationProblem(k.longOperationSeconds);
}

std::string loadsMessageProblem(const Loads& l, const std::vector<std::string>& expected) {
  if (auto p = loadsProblem(l.bodies, expected, false); !p.empty()) return p;
  if (!finite(l.flowRate) || !finite(l.pressureDrop))
    return common::concat("flow rate ", l.flowRate, " or pressure drop ", l.pressureDrop, " is not finite");
  return longOperationProblem(l.longOperationSeconds);
}

std::string statusProblem(const Status& s) {
  if (finite(s.activitySeconds) && s.activitySeconds >= 0.0 && finite(s.activityElapsed) && s.activityElapsed >= 0.0 &&
      s.activityElapsed <= s.activitySeconds)
    return "";
  return common::concat("its long-operation times (", s.activitySeconds, " s, ", s.activityElapsed,
                        " s) are not finite, negative or inconsistent");
}

Verdict judgeAnswer(const Header& got, const Header& awaited, const std::string& contentProblem) {
  if (got.runId != awaited.runId) return Verdict::reject("it belongs to another run (\"" + got.runId.substr(0, 80) + "\")");
  if (!contentProblem.empty()) return Verdict::reject(contentProblem);
  const int order = compareSteps(got, awaited);
  if (order != 0)
    return Verdict::reject(common::concat(stepText(got), order < 0 ? " is a step already done" : " is a later step",
                                          " (awaiting ", stepText(awaited), ")"));
  return Verdict::accept();
}

void RejectionLog::reject(const std::string& reason) {
  ++count_;
  std::string key;
  for (char c : reason.substr(0, 200))
    if (!std::isdigit(static_cast<unsigned char>(c))) key += c;
  if (!byReason_.count(key) && byReason_.size() >= 200) key = "(other reasons)";
  const long n = ++byReason_[key];
  if (n <= 3 || n % 100 == 0)
    common::logWarning("rejected a ", what_, ": ", reason, n > 3 ? common::concat(" (", n, " for this reason so far)") : "");
}

} // namespace fsi::transport
