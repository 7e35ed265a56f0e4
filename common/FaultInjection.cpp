#include "common/FaultInjection.hpp"

#include "common/Log.hpp"
#include "common/LongOperation.hpp"

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace fsi::common {

bool faultRequested(const std::string& process, const std::string& fault, std::uint32_t window) {
  const char* env = std::getenv("FSI_FAULT");
  if (env == nullptr || *env == '\0') return false;
  std::istringstream in(env);
  std::string item;
  const std::string wanted = process + ":" + fault + "@" + std::to_string(window);
  while (std::getline(in, item, ','))
    if (item == wanted) return true;
  return false;
}

void blockForever(const std::string& what) {
  logWarning("FSI_FAULT: ", what, " (a test asked for this fault)");
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

void holdLongOperation(const std::string& what, double seconds) {
  logWarning("FSI_FAULT: ", what, " (a test asked for this fault)");
  const LongOperation remeshing("remeshing");
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

} // namespace fsi::common
