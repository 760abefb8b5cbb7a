#pragma once
// inputs.csv: every exchange-step sample of every input of a run (u_i, ud_i of the road, delta
// of the driver) with its step, in %.17g, so that a recording can be fed back into the plant and
// replayed bit for bit (`roadrig replay`). Written by `roadrig run` and by the monitor through
// the same code.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "monitor/core/csv_writer.h"

namespace roadrig::monitor {

/// The columns: step, t, u1..u4, ud1..ud4, delta (wheels FR, FL, RR, RL; m, m/s, rad).
extern const std::vector<const char*> kInputsHeader;

struct InputsRow {
  std::uint64_t step = 0;
  double t_s = 0.0;
  std::array<double, 4> u_m{};
  std::array<double, 4> ud_m_per_s{};
  double delta_rad = 0.0;
};

class InputsWriter {
 public:
  bool Open(const std::string& path, bool flush_rows, std::string* error) {
    return csv_.Open(path, kInputsHeader, flush_rows, error);
  }
  bool Write(const InputsRow& row);
  bool Close(std::string* error) { return csv_.Close(error); }
  long long rows() const { return csv_.rows(); }

 private:
  CsvWriter csv_;
};

/// Reads an inputs.csv. False with `error` naming the file, line and column of the first thing
/// wrong (a wrong header, a short row, a number that does not parse).
bool ReadInputs(const std::string& path, std::vector<InputsRow>* rows, std::string* error);

}  // namespace roadrig::monitor
