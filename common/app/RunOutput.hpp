#pragma once
/// \file RunOutput.hpp
/// The `[time]` and `[output]` settings every process shares.

#include "common/Config.hpp"

#include <filesystem>

namespace fsi::common {

/// Time windows and output folder of a run.
struct RunSettings {
  double dt = 0.0;                     ///< window length [s]
  double end = 0.0;                    ///< end time [s]
  std::filesystem::path outputDir;     ///< absolute output folder
  /// Number of windows from 0 to end (the last one may end a hair past `end`).
  std::uint32_t windows() const;
};

/// Reads `[time] dt, end` and `[output] dir` (relative to the case folder; `outOverride` wins when not empty).
RunSettings readRunSettings(const Config& config, const std::filesystem::path& outOverride = {});

/// Sections read by readRunSettings plus `own` (for Config::rejectUnknown).
inline std::vector<std::string> runSectionsAnd(const std::string& own) { return {"time", "output", own}; }

} // namespace fsi::common
