#pragma once
/// \file RunOutput.hpp
/// The settings every process shares: `[time]`, `[output]`, `[checkpoint]` and `[watchdog]`.

#include "common/Config.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fsi::common {

/// When the coupler has all three processes write a checkpoint (`[checkpoint]`).
struct CheckpointSettings {
  long interval = 0;        ///< every this many windows (0: never)
  double wallInterval = 0;  ///< and/or every this many seconds of wall time [s] (0: never)
  long keep = 2;            ///< complete checkpoints kept (older ones are removed)
  /// True when checkpoints are written at all.
  bool enabled() const { return interval > 0 || wallInterval > 0; }
};

/// How long the coupler waits for a solver's answer (`[watchdog]`).
struct WatchdogSettings {
  double timeout = 0.0;      ///< seconds per answer; 0: automatic (see the README)
  double factor = 20.0;      ///< automatic: this many times the longest answer of the first windows
  double minTimeout = 30.0;  ///< automatic: never less than this [s]
  double longOperationTimeout = 3600.0; ///< the longest one long operation (a remesh) of a solver may last [s]
};

/// Time windows, output folder, checkpoints and watchdog of a run.
struct RunSettings {
  double dt = 0.0;                     ///< window length [s]
  double end = 0.0;                    ///< end time [s]
  std::filesystem::path outputDir;     ///< absolute output folder
  CheckpointSettings checkpoint;       ///< [checkpoint]
  WatchdogSettings watchdog;           ///< [watchdog]
  /// Number of windows from 0 to end (the last one may end a hair past `end`).
  std::uint32_t windows() const;
};

/// Reads `[time] dt, end`, `[output] dir` (relative to the case folder; `outOverride` wins when
/// not empty), `[checkpoint]` and `[watchdog]`. An empty `[output] dir` is refused.
RunSettings readRunSettings(const Config& config, const std::filesystem::path& outOverride = {});

/// Sections read by readRunSettings plus `own` (for Config::rejectUnknown).
inline std::vector<std::string> runSectionsAnd(const std::string& own) {
  return {"time", "output", "checkpoint", "watchdog", own};
}

/// Keys (or sections) whose change does not change the solution, so a run may resume with them
/// changed: the end time, the outputs, checkpoints and the watchdog.
inline std::vector<std::string> physicsNeutralKeys() {
  return {"time.end", "output", "checkpoint", "watchdog", "fluid.output"};
}

/// Parses a command-line number of seconds in [min, max]; fsi::Error naming `option` otherwise.
double parseSeconds(const std::string& option, const std::string& text, double min, double max);

} // namespace fsi::common
