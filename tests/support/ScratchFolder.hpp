#pragma once
/// \file ScratchFolder.hpp
/// Scratch folders of a test process, removed at its end when every test passed.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace fsi::test {

/// The scratch folders of this process: removed at its end when every test passed, kept after a
/// failure and when FSI_KEEP_SCRATCH is set.
class ScratchFolders final {
public:
  ~ScratchFolders() {
    const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
    if (std::getenv("FSI_KEEP_SCRATCH") || unit->failed_test_count() > 0) return;
    std::error_code ignored;
    for (const auto& d : dirs_) std::filesystem::remove_all(d, ignored);
  }
  /// Registers `dir` for removal (once).
  void add(const std::filesystem::path& dir) {
    for (const auto& d : dirs_)
      if (d == dir) return;
    dirs_.push_back(dir);
  }

private:
  std::vector<std::filesystem::path> dirs_;
};

/// `<temp>/<name>_<pid>`: one folder per test process, since CTest runs the tests of one
/// executable in parallel. Created if missing; `fresh` empties it first.
inline std::filesystem::path scratchFolder(const std::string& name, bool fresh = true) {
  static ScratchFolders folders;
  const auto dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  if (fresh) std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  folders.add(dir);
  return dir;
}

} // namespace fsi::test
