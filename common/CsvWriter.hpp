#pragma once
/// \file CsvWriter.hpp
/// Row-by-row CSV output that is flushed after each row, so a crash loses nothing written.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fsi::common {

/// Writes a CSV file with a fixed header; each row is flushed to disk at once.
class CsvWriter {
public:
  /// Creates (truncates) `file` and writes the header line.
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Writes one row of numbers (17 significant digits, so values round-trip exactly).
  void row(const std::vector<double>& values);
  /// Writes one row of already formatted fields.
  void rowText(const std::vector<std::string>& fields);
  /// Number of columns.
  std::size_t columns() const { return columns_; }

private:
  std::FILE* file_ = nullptr;
  std::size_t columns_;
  std::filesystem::path path_;
};

/// Formats a number with 17 significant digits.
std::string formatNumber(double v);

} // namespace fsi::common
