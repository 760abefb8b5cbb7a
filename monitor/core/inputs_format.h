#pragma once
// The text of inputs.csv: every exchange-step sample of every input of a run (u_i, ud_i of the
// road, delta of the driver) with its step, in %.17g, so that a recording can be fed back into
// the plant and replayed bit for bit (`roadrig replay`). Pure: formats and parses lines; the
// file is monitor/recording/inputs_file.h's, written by `roadrig run` and by the monitor alike.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace roadrig::monitor {

/// The columns: step, t, u1..u4, ud1..ud4, delta (wheels FR, FL, RR, RL; m, m/s, rad).
extern const std::vector<const char*> kInputsHeader;

/// One row of inputs.csv: the inputs the plant took at exchange step `step`.
struct InputsRow {
  std::uint64_t step = 0;
  double t_s = 0.0;
  std::array<double, 4> u_m{};
  std::array<double, 4> ud_m_per_s{};
  double delta_rad = 0.0;
};

/// The header line of inputs.csv, with its '\n'.
std::string InputsHeaderLine();

/// Appends one row of inputs.csv, with its '\n'. Allocates only when *out must grow.
void AppendInputsRow(const InputsRow& row, std::string* out);

/// Parses one data line of inputs.csv (without its '\n'). False with `error` naming the column
/// of the first thing wrong (a short row, a number that does not parse); the caller adds the
/// file and line.
bool ParseInputsRow(const std::string& line, InputsRow* row, std::string* error);

}  // namespace roadrig::monitor
