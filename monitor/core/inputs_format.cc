#include "monitor/core/inputs_format.h"

#include <cstdlib>

#include "monitor/core/csv_format.h"

namespace roadrig::monitor {

const std::vector<const char*> kInputsHeader = {"step", "t",   "u1",  "u2",  "u3",   "u4",
                                                "ud1",  "ud2", "ud3", "ud4", "delta"};

std::string InputsHeaderLine() { return CsvHeaderLine(kInputsHeader); }

void AppendInputsRow(const InputsRow& r, std::string* out) {
  const std::array<double, 10> values = {
      r.t_s,           r.u_m[0],        r.u_m[1],        r.u_m[2],        r.u_m[3],
      r.ud_m_per_s[0], r.ud_m_per_s[1], r.ud_m_per_s[2], r.ud_m_per_s[3], r.delta_rad};
  AppendCsvRow(r.step, values, out);
}

bool ParseInputsRow(const std::string& line, InputsRow* row, std::string* error) {
  const std::vector<std::string> cells = SplitCsvLine(line);
  if (cells.size() != kInputsHeader.size()) {
    *error = std::to_string(cells.size()) + " columns, not " + std::to_string(kInputsHeader.size());
    return false;
  }
  double v[10];
  for (std::size_t c = 1; c < cells.size(); ++c) {
    std::string why;
    if (!ParseCsvNumber(cells[c], &v[c - 1], &why)) {
      *error = std::string("column ") + kInputsHeader[c] + ": '" + cells[c] + "' is " + why;
      return false;
    }
  }
  char* end = nullptr;
  const unsigned long long step = std::strtoull(cells[0].c_str(), &end, 10);
  if (cells[0].empty() || *end != '\0' || cells[0][0] == '-') {
    *error = "column step: '" + cells[0] + "' is not a step number";
    return false;
  }
  InputsRow r;
  r.step = step;
  r.t_s = v[0];
  for (int i = 0; i < 4; ++i) {
    r.u_m[static_cast<std::size_t>(i)] = v[1 + i];
    r.ud_m_per_s[static_cast<std::size_t>(i)] = v[5 + i];
  }
  r.delta_rad = v[9];
  *row = r;
  return true;
}

}  // namespace roadrig::monitor
