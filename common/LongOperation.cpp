#include "common/LongOperation.hpp"

#include <chrono>
#include <mutex>

namespace fsi::common {

namespace {
using Clock = std::chrono::steady_clock;

struct Registry {
  std::mutex mutex;
  int depth = 0;
  std::string what;
  Clock::time_point started;
  double done = 0.0; // seconds of the operations that have ended
};

Registry& registry() {
  static Registry r;
  return r;
}
} // namespace

LongOperation::LongOperation(std::string what) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (r.depth++ == 0) {
    r.what = std::move(what);
    r.started = Clock::now();
  }
}

LongOperation::~LongOperation() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (--r.depth == 0) {
    r.done += std::chrono::duration<double>(Clock::now() - r.started).count();
    r.what.clear();
  }
}

LongOperationStatus longOperationStatus() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  LongOperationStatus s{r.what, r.done, 0.0};
  if (r.depth > 0) {
    s.current = std::chrono::duration<double>(Clock::now() - r.started).count();
    s.seconds += s.current;
  }
  return s;
}

} // namespace fsi::common
