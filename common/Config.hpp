#pragma once
/// \file Config.hpp
/// A case configuration (case.toml plus command-line overrides) with typed, range-checked
/// look-ups, detection of unknown keys, and the fully resolved configuration for the record.

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fsi::common {

/// Accepted interval of a real or integer setting; bounds are inclusive unless stated.
struct Range {
  double min = -std::numeric_limits<double>::infinity(); ///< lower bound
  double max = std::numeric_limits<double>::infinity();  ///< upper bound
  bool minExclusive = false;                             ///< true: value must be > min
  bool maxExclusive = false;                             ///< true: value must be < max

  /// Values > 0.
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  /// Values >= 0.
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  /// Values in [lo, hi].
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// Values in (lo, hi].
  static Range leftOpen(double lo, double hi) { return {lo, hi, true, false}; }
  /// True when v lies in the range.
  bool contains(double v) const;
  /// Human-readable description such as "> 0" or "in [0, 1]".
  std::string describe() const;
};

/// A case configuration. Keys are dotted paths "section.key" (sections may nest).
/// Every look-up records the key as known and its value (or default) as resolved.
class Config {
public:
  /// Loads a TOML file and applies "section.key=value" overrides (values in TOML syntax,
  /// bare words taken as strings). Throws fsi::Error naming the file on any problem.
  static Config load(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
  /// Parses TOML text as if it came from `file` (used by tests and fuzzing), then applies the
  /// overrides as load() does.
  static Config fromString(const std::string& text, const std::filesystem::path& file = "case.toml",
                           const std::vector<std::string>& overrides = {});

  Config(Config&&) noexcept;
  Config& operator=(Config&&) noexcept;
  ~Config();

  /// Real value (integers accepted) with optional default, checked against `range`; `unit` is for messages.
  double real(const std::string& key, std::optional<double> def, Range range = {}, const std::string& unit = "") const;
  /// Integer value with optional default, checked against `range`.
  long integer(const std::string& key, std::optional<long> def, Range range = {}) const;
  /// Boolean value with optional default.
  bool boolean(const std::string& key, std::optional<bool> def) const;
  /// String value with optional default; when `choices` is not empty the value must be one of them.
  std::string text(const std::string& key, std::optional<std::string> def,
                   const std::vector<std::string>& choices = {}) const;
  /// Path of an existing file, relative paths resolved against the case folder; stored absolute.
  std::filesystem::path existingFile(const std::string& key, std::optional<std::string> def = std::nullopt) const;
  /// Array of reals with optional default, each checked against `range`.
  std::vector<double> reals(const std::string& key, std::optional<std::vector<double>> def, Range range = {},
                            std::size_t size = 0) const;
  /// True when the key is present in the file or overrides.
  bool has(const std::string& key) const;
  /// Names of the sub-tables of a section (e.g. patch names under "fluid.patches").
  std::vector<std::string> subsections(const std::string& section) const;
  /// Names of the values of a section that are not tables (e.g. under "fluid.mesh_parameters").
  std::vector<std::string> keys(const std::string& section) const;

  /// Throws fsi::Error listing every key under the given sections that no look-up asked for,
  /// together with the accepted keys of its section. With an empty list, checks the whole file
  /// (including unknown sections).
  void rejectUnknown(const std::vector<std::string>& sections = {}) const;

  /// The file the configuration came from.
  const std::filesystem::path& file() const;
  /// The folder of that file: relative paths in the case are resolved against it.
  std::filesystem::path caseDir() const;
  /// Every value looked up so far (defaults included), as TOML text.
  std::string resolvedToml() const;
  /// The files named by the keys read through existingFile(), by key (absolute paths).
  const std::map<std::string, std::filesystem::path>& inputFiles() const;
  /// Compares the values looked up so far with a configuration recorded by resolvedToml(), keys
  /// under the `ignore` prefixes (sections or keys) left out. Returns the first difference, such as
  /// "[coupling] w = 0.02 now, 0.01 recorded", or nothing when they agree.
  std::optional<std::string> differenceFrom(const std::string& otherResolved,
                                            const std::vector<std::string>& ignore) const;
  /// Every difference differenceFrom() would find, in key order (empty when they agree).
  std::vector<std::string> differencesFrom(const std::string& otherResolved,
                                           const std::vector<std::string>& ignore) const;

  /// Prefix for messages about `key`: "<file>: [section] key".
  std::string where(const std::string& key) const;

private:
  Config();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace fsi::common
