#pragma once
// trace.csv on disk (docs/model.md Appendix B): the one writer of the trace, for the in-process run
// and the monitor alike. The text of a row is monitor/core/trace_format.h's.

#include <string>

#include "monitor/core/trace_format.h"
#include "monitor/recording/csv_file.h"

namespace roadrig::monitor {

/// Writes trace.csv (a CsvWriter with the header of Appendix B). Rows are flushed as written
/// when `flush_rows` is set, so that a process killed mid-run leaves a file that parses and is a
/// prefix of the full trace.
class TraceWriter {
 public:
  /// Creates `path` and writes the header. False with `error` set when it cannot.
  bool Open(const std::string& path, bool flush_rows, std::string* error) {
    return csv_.Open(path, kTraceHeader, flush_rows, error);
  }
  /// Appends one row.
  bool Write(const TraceValues& row) { return csv_.Write(row); }
  /// Flushes and closes; false with `error` when the data did not reach the file.
  bool Close(std::string* error) { return csv_.Close(error); }
  long long rows() const { return csv_.rows(); }

 private:
  CsvWriter csv_;
};

}  // namespace roadrig::monitor
