#include "common/Log.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>

namespace fsi::common {
namespace {
std::mutex logMutex;
std::string logName = "fsi";
LogLevel minLevel = LogLevel::Info;

const char* levelText(LogLevel level) {
  switch (level) {
  case LogLevel::Debug: return "debug";
  case LogLevel::Info: return "info";
  case LogLevel::Warning: return "warning";
  case LogLevel::Error: return "error";
  }
  return "?";
}
} // namespace

void setLogName(const std::string& name) {
  std::lock_guard lock(logMutex);
  logName = name;
}

void setLogLevel(LogLevel level) {
  std::lock_guard lock(logMutex);
  minLevel = level;
}

void logLine(LogLevel level, const std::string& text) {
  std::lock_guard lock(logMutex);
  if (level < minLevel) return;
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm local{};
  localtime_r(&seconds, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%H:%M:%S", &local);
  std::fprintf(stderr, "%s.%03d %s %s: %s\n", stamp, static_cast<int>(millis), logName.c_str(),
               levelText(level), text.c_str());
  std::fflush(stderr);
}

} // namespace fsi::common
