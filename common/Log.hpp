#pragma once
/// \file Log.hpp
/// Minimal thread-safe logging to standard error, prefixed with time, process and level.

#include "common/Error.hpp"

#include <string>

namespace fsi::common {

/// Severity of a log line.
enum class LogLevel { Debug, Info, Warning, Error };

/// Sets the process name shown in every line (e.g. "fsi-fluid").
void setLogName(const std::string& name);
/// Sets the lowest level that is printed (default Info).
void setLogLevel(LogLevel level);
/// Writes one line at the given level.
void logLine(LogLevel level, const std::string& text);

/// Logs the concatenated arguments at Info level.
template <class... Args> void logInfo(const Args&... args) { logLine(LogLevel::Info, concat(args...)); }
/// Logs the concatenated arguments at Warning level.
template <class... Args> void logWarning(const Args&... args) { logLine(LogLevel::Warning, concat(args...)); }
/// Logs the concatenated arguments at Error level.
template <class... Args> void logError(const Args&... args) { logLine(LogLevel::Error, concat(args...)); }
/// Logs the concatenated arguments at Debug level.
template <class... Args> void logDebug(const Args&... args) { logLine(LogLevel::Debug, concat(args...)); }

} // namespace fsi::common
