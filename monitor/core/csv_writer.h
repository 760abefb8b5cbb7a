#pragma once
// A CSV file of numbers as roadrig's recordings write them: one header line, then rows of
// doubles with 17 significant digits (%.17g, so that every value round-trips exactly), optionally
// led by an integer step. Rows are flushed as written when asked, so that a process killed
// mid-run leaves a file that parses and is a prefix of the full one.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace roadrig::monitor {

/// The cells of one line of such a file, split at commas (numbers only: no quoting).
std::vector<std::string> SplitCsvLine(const std::string& line);

class CsvWriter {
 public:
  CsvWriter() = default;
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Creates `path` and writes `header`. False with `error` set when it cannot.
  bool Open(const std::string& path, const std::vector<const char*>& header, bool flush_rows,
            std::string* error);
  /// Appends one row of numbers.
  bool Write(std::span<const double> values);
  /// Appends one row: the integer `step`, then the numbers.
  bool Write(std::uint64_t step, std::span<const double> values);
  /// Flushes and closes; false with `error` when the data did not reach the file.
  bool Close(std::string* error);
  bool is_open() const { return file_ != nullptr; }
  long long rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  bool EndRow(std::span<const double> values);
  std::FILE* file_ = nullptr;
  bool flush_rows_ = false;
  long long rows_ = 0;
  std::string path_;
};

}  // namespace roadrig::monitor
