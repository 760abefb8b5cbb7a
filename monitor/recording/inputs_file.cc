#include "monitor/recording/inputs_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "config/config_error.h"

namespace roadrig::monitor {

bool InputsWriter::Write(const InputsRow& row) {
  line_.clear();
  AppendInputsRow(row, &line_);
  return csv_.WriteRow(line_);
}

std::vector<InputsRow> ReadInputs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path, "", std::strerror(errno));
  std::string line;
  std::string expected_header = InputsHeaderLine();
  expected_header.pop_back();  // getline drops the '\n'
  if (!std::getline(in, line) || line != expected_header) {
    throw config::ConfigError(path + ":1", "", "the header is not '" + expected_header + "'");
  }
  std::vector<InputsRow> rows;
  for (long long number = 2; std::getline(in, line); ++number) {
    InputsRow row;
    std::string bad;
    if (!ParseInputsRow(line, &row, &bad)) {
      throw config::ConfigError(path + ":" + std::to_string(number), "", bad);
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace roadrig::monitor
