#pragma once
/// \file Error.hpp
/// The project's exception type and the FSI_CHECK macro for user-caused errors.

#include <sstream>
#include <stdexcept>
#include <string>

namespace fsi {

/// Error a user can cause (bad input, lost peer, failed solve); carries a readable message.
class Error : public std::runtime_error {
public:
  /// Creates an error with the given message.
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

namespace common {
/// Concatenates any streamable arguments into one string.
template <class... Args>
std::string concat(const Args&... args) {
  std::ostringstream out;
  (out << ... << args);
  return out.str();
}
} // namespace common

} // namespace fsi

/// Throws fsi::Error built from the remaining arguments when cond is false.
#define FSI_CHECK(cond, ...)                                                   \
  do {                                                                         \
    if (!(cond)) throw ::fsi::Error(::fsi::common::concat(__VA_ARGS__));       \
  } while (false)
