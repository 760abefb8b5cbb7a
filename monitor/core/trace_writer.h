#pragma once
// The trace file of MODEL.md Appendix B: one header line, one row per output interval, numbers
// with 17 significant digits so that a trace round-trips exactly. The one writer of trace.csv,
// for the in-process run and the monitor alike.

#include <array>
#include <string>

#include "monitor/core/csv_writer.h"

namespace roadrig::monitor {

/// Columns of trace.csv, in the order of Appendix B.
inline constexpr int kTraceColumns = 46;
extern const std::array<const char*, kTraceColumns> kTraceHeader;
using TraceValues = std::array<double, kTraceColumns>;

/// Writes trace.csv (a CsvWriter with the header of Appendix B). Rows are flushed as written
/// when `flush_rows` is set, so that a process killed mid-run leaves a file that parses and is a
/// prefix of the full trace.
class TraceWriter {
 public:
  /// Creates `path` and writes the header. False with `error` set when it cannot.
  bool Open(const std::string& path, bool flush_rows, std::string* error);
  /// Appends one row.
  bool Write(const TraceValues& row) { return csv_.Write(row); }
  /// Flushes and closes; false with `error` when the data did not reach the file.
  bool Close(std::string* error) { return csv_.Close(error); }
  long long rows() const { return csv_.rows(); }

 private:
  CsvWriter csv_;
};

/// Formats one double as trace.csv does (%.17g).
std::string FormatDouble(double value);

}  // namespace roadrig::monitor
