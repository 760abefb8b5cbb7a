#include "monitor/recording/csv_file.h"

#include <cerrno>
#include <cstring>

#include "monitor/core/csv_format.h"

namespace roadrig::monitor {

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

bool CsvWriter::Open(const std::string& path, std::span<const char* const> header, bool flush_rows,
                     std::string* error) {
  path_ = path;
  flush_rows_ = flush_rows;
  rows_ = 0;
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    *error = path + ": " + std::strerror(errno);
    return false;
  }
  const std::string line = CsvHeaderLine(header);
  std::fwrite(line.data(), 1, line.size(), file_);
  if (flush_rows_) std::fflush(file_);
  return true;
}

bool CsvWriter::Write(std::span<const double> values) {
  line_.clear();
  AppendCsvRow(values, &line_);
  return WriteRow(line_);
}

bool CsvWriter::Write(std::uint64_t step, std::span<const double> values) {
  line_.clear();
  AppendCsvRow(step, values, &line_);
  return WriteRow(line_);
}

bool CsvWriter::WriteRow(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), file_);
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
