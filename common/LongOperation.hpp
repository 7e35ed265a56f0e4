#pragma once
/// \file LongOperation.hpp
/// A long operation under way in this process (a remesh, say). The heartbeat reports it, and the
/// coupler does not count its time against the deadline of an answer.

#include <string>

namespace fsi::common {

/// Marks a long operation for its lifetime. Scopes may nest (the outermost one names the
/// operation); they belong to the process's main thread.
class LongOperation {
public:
  /// Starts the operation `what` (a gerund: "remeshing").
  explicit LongOperation(std::string what);
  /// Ends it and adds its duration to the process's total.
  ~LongOperation();
  LongOperation(const LongOperation&) = delete;
  LongOperation& operator=(const LongOperation&) = delete;
};

/// What this process is doing and has done in long operations.
struct LongOperationStatus {
  std::string what;      ///< the operation under way, "" when none is
  double seconds = 0.0;  ///< total time spent in long operations, the current one included [s]
  double current = 0.0;  ///< how long the operation under way has lasted [s]
};

/// The status now (safe to call from any thread).
LongOperationStatus longOperationStatus();

} // namespace fsi::common
