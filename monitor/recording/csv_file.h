#pragma once
// A CSV file of numbers written as the recordings write them (the text is monitor/core's
// csv_format.h). Rows are flushed as written when asked, so that a process killed mid-run leaves
// a file that parses and is a prefix of the full one.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace roadrig::monitor {

/// Writes one CSV file: a header, then rows. Not real-time safe (file I/O).
class CsvWriter {
 public:
  CsvWriter() = default;
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Creates `path` and writes `header`. False with `error` set when it cannot.
  bool Open(const std::string& path, std::span<const char* const> header, bool flush_rows,
            std::string* error);
  /// Appends one row of numbers.
  bool Write(std::span<const double> values);
  /// Appends one row: the integer `step`, then the numbers.
  bool Write(std::uint64_t step, std::span<const double> values);
  /// Appends one row already formatted, with its '\n' (counted as one row).
  bool WriteRow(const std::string& text);
  /// Flushes and closes; false with `error` when the data did not reach the file.
  bool Close(std::string* error);
  bool is_open() const { return file_ != nullptr; }
  long long rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  std::FILE* file_ = nullptr;
  bool flush_rows_ = false;
  long long rows_ = 0;
  std::string path_;
  std::string line_;  // the row being written; keeps its capacity from row to row
};

}  // namespace roadrig::monitor
