#include "monitor/core/inputs_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace roadrig::monitor {

const std::vector<const char*> kInputsHeader = {"step", "t",   "u1",  "u2",  "u3",   "u4",
                                                "ud1",  "ud2", "ud3", "ud4", "delta"};

bool InputsWriter::Write(const InputsRow& r) {
  const std::array<double, 10> values = {
      r.t_s,           r.u_m[0],        r.u_m[1],        r.u_m[2],        r.u_m[3],
      r.ud_m_per_s[0], r.ud_m_per_s[1], r.ud_m_per_s[2], r.ud_m_per_s[3], r.delta_rad};
  return csv_.Write(r.step, values);
}

bool ReadInputs(const std::string& path, std::vector<InputsRow>* rows, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": " + std::strerror(errno);
    return false;
  }
  std::string line;
  std::string expected_header;
  for (std::size_t i = 0; i < kInputsHeader.size(); ++i) {
    expected_header += std::string(i == 0 ? "" : ",") + kInputsHeader[i];
  }
  if (!std::getline(in, line) || line != expected_header) {
    *error = path + ":1: the header is not '" + expected_header + "'";
    return false;
  }
  rows->clear();
  for (long long number = 2; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != kInputsHeader.size()) {
      *error = where + std::to_string(cells.size()) + " columns, not " +
               std::to_string(kInputsHeader.size());
      return false;
    }
    double v[10];
    for (std::size_t c = 1; c < cells.size(); ++c) {
      char* end = nullptr;
      v[c - 1] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0') {
        *error = where + "column " + kInputsHeader[c] + ": '" + cells[c] + "' is not a number";
        return false;
      }
    }
    char* end = nullptr;
    const unsigned long long step = std::strtoull(cells[0].c_str(), &end, 10);
    if (cells[0].empty() || *end != '\0' || cells[0][0] == '-') {
      *error = where + "column step: '" + cells[0] + "' is not a step number";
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
    rows->push_back(r);
  }
  return true;
}

}  // namespace roadrig::monitor
