#include "monitor/core/csv_writer.h"

#include <cerrno>
#include <cstring>

namespace roadrig::monitor {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

bool CsvWriter::Open(const std::string& path, const std::vector<const char*>& header,
                     bool flush_rows, std::string* error) {
  path_ = path;
  flush_rows_ = flush_rows;
  rows_ = 0;
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    *error = path + ": " + std::strerror(errno);
    return false;
  }
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::fputs(header[i], file_);
    std::fputc(i + 1 < header.size() ? ',' : '\n', file_);
  }
  if (flush_rows_) std::fflush(file_);
  return true;
}

bool CsvWriter::Write(std::span<const double> values) { return EndRow(values); }

bool CsvWriter::Write(std::uint64_t step, std::span<const double> values) {
  std::fprintf(file_, values.empty() ? "%llu\n" : "%llu,", static_cast<unsigned long long>(step));
  return EndRow(values);
}

bool CsvWriter::EndRow(std::span<const double> values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::fprintf(file_, i + 1 < values.size() ? "%.17g," : "%.17g\n", values[i]);
  }
  ++rows_;
  if (flush_rows_) std::fflush(file_);
  return std::ferror(file_) == 0;
}

bool CsvWriter::Close(std::string* error) {
  if (file_ == nullptr) return true;
  const bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) {
    *error = path_ + ": write failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace roadrig::monitor
