#include "common/CsvWriter.hpp"

#include "common/Error.hpp"

namespace fsi::common {

std::string formatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : columns_(columns.size()), path_(file) {
  file_ = std::fopen(file.c_str(), "w");
  FSI_CHECK(file_ != nullptr, file.string(), ": cannot create the file");
  rowText(columns);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::row(const std::vector<double>& values) {
  std::vector<std::string> fields;
  fields.reserve(values.size());
  for (double v : values) fields.push_back(formatNumber(v));
  rowText(fields);
}

void CsvWriter::rowText(const std::vector<std::string>& fields) {
  FSI_CHECK(fields.size() == columns_, path_.string(), ": a row has ", fields.size(), " fields, the header ",
            columns_);
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + fields[i];
  line += '\n';
  FSI_CHECK(std::fputs(line.c_str(), file_) >= 0 && std::fflush(file_) == 0, path_.string(), ": write failed");
}

} // namespace fsi::common
