#pragma once
/// \file SampleCheck.hpp
/// Validation of received coupling samples: a sample of another run, of a step other than the
/// one awaited, with other bodies than the run's, or with a value that is not finite is rejected
/// with a reason and never applied. Checks come in this order: run, content, step, so that every
/// kind of bad content is caught whatever header it carries.

#include "common/transport/Messages.hpp"

#include <map>
#include <string>
#include <vector>

namespace fsi::transport {

/// What a receiver does with a sample.
struct Verdict {
  enum class Kind { Accept, Skip, Reject };
  Kind kind = Kind::Accept;   ///< take it, drop it silently (not meant for this receiver), or refuse it
  std::string reason;         ///< why it is refused
  /// The sample is the one awaited.
  static Verdict accept() { return {Kind::Accept, ""}; }
  /// The sample is not for this receiver (another solver's command, a step it does not need).
  static Verdict skip() { return {Kind::Skip, ""}; }
  /// The sample is invalid.
  static Verdict reject(std::string why) { return {Kind::Reject, std::move(why)}; }
};

/// -1, 0 or 1 as step (window, iteration) `a` comes before, is, or comes after `b`.
int compareSteps(const Header& a, const Header& b);
/// "window W iteration I".
std::string stepText(const Header& h);

/// Problem with a list of body names against the run's bodies ("" when they are the same, in order).
std::string bodiesProblem(const std::vector<std::string>& names, const std::vector<std::string>& expected);
/// Problem with kinematics: bodies, or a value that is not finite ("" when none).
std::string kinematicsProblem(const std::vector<BodyKinematics>& k, const std::vector<std::string>& expected);
/// Problem with loads: bodies (an empty list is allowed when `allowEmpty`), or a value that is not finite.
std::string loadsProblem(const std::vector<BodyLoads>& l, const std::vector<std::string>& expected, bool allowEmpty);
/// Problem with a solver's total time in long operations: not finite, negative or beyond 1e9 s.
std::string longOperationProblem(double seconds);
/// Problem with a Kinematics answer: its bodies' kinematics and its long-operation time.
std::string kinematicsMessageProblem(const Kinematics& k, const std::vector<std::string>& expected);
/// Problem with a Loads answer: its bodies' loads, flow rate, pressure drop and long-operation time.
std::string loadsMessageProblem(const Loads& l, const std::vector<std::string>& expected);
/// Problem with a heartbeat's long-operation times (not finite, negative, or the current one
/// longer than the total).
std::string statusProblem(const Status& s);

/// Verdict on an answer the coupler awaits: another run, a content problem, then any other step
/// than `awaited` are rejected.
Verdict judgeAnswer(const Header& got, const Header& awaited, const std::string& contentProblem);

/// Logs refused samples of one kind: for each reason (its text without the numbers in it) the
/// first 3, then one in 100 with the count so far, so that a flood neither drowns the log nor
/// hides the other reasons; at most 200 reasons are told apart.
class RejectionLog {
public:
  /// `what` names the samples, e.g. "Loads sample".
  explicit RejectionLog(std::string what) : what_(std::move(what)) {}
  /// Records and (maybe) logs one refusal.
  void reject(const std::string& reason);
  /// Refusals so far.
  long count() const { return count_; }

private:
  std::string what_;
  long count_ = 0;
  std::map<std::string, long> byReason_;
};

} // namespace fsi::transport
