#pragma once
/// \file FuzzSupport.hpp
/// What every fuzz harness shares: a scratch folder of its own, and the rule that malformed
/// input may only end in an fsi::Error with a message; any other outcome is a defect.

#include "common/Error.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fsi::fuzz {

/// A folder of this process for the harness's files, removed when the process exits normally
/// (a crash leaves it with the input that caused it).
inline const std::filesystem::path& scratch() {
  struct Folder {
    std::filesystem::path path;
    Folder() : path(std::filesystem::temp_directory_path() / ("fsi-fuzz-" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

/// Writes `size` bytes to a file of the scratch folder and returns its path.
inline std::filesystem::path writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const auto file = scratch() / name;
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

/// Runs `f`: returning or throwing fsi::Error with a message is fine; any other exception is a defect.
template <class F> void expectCleanOutcome(F&& f) {
  try {
    f();
  } catch (const fsi::Error& e) {
    if (std::string(e.what()).empty()) {
      std::fprintf(stderr, "fsi::Error without a message\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an fsi::Error: %s\n", e.what());
    std::abort();
  }
}

} // namespace fsi::fuzz
