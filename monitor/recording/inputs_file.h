#pragma once
// inputs.csv on disk: written by `roadrig run` and by the monitor through the same code, read
// back by `roadrig replay`. The text of a row is monitor/core/inputs_format.h's.

#include <string>
#include <vector>

#include "monitor/core/inputs_format.h"
#include "monitor/recording/csv_file.h"

namespace roadrig::monitor {

/// Writes inputs.csv: the header, then one row per exchange step.
class InputsWriter {
 public:
  /// Creates `path` and writes the header. False with `error` set when it cannot.
  bool Open(const std::string& path, bool flush_rows, std::string* error) {
    return csv_.Open(path, kInputsHeader, flush_rows, error);
  }
  /// Appends one row.
  bool Write(const InputsRow& row);
  /// Flushes and closes; false with `error` when the data did not reach the file.
  bool Close(std::string* error) { return csv_.Close(error); }
  long long rows() const { return csv_.rows(); }

 private:
  CsvWriter csv_;
  std::string line_;  // the row being written; keeps its capacity from row to row
};

/// Reads an inputs.csv. Throws config::ConfigError naming the file and line ("FILE:LINE") and the
/// column of the first thing wrong (a wrong header, a short row, a number that does not parse).
std::vector<InputsRow> ReadInputs(const std::string& path);

}  // namespace roadrig::monitor
