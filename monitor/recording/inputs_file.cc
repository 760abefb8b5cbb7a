#include "monitor/recording/inputs_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace roadrig::monitor {

bool InputsWriter::Write(const InputsRow& row) {
  line_.clear();
  AppendInputsRow(row, &line_);
  return csv_.WriteRow(line_);
}

bool ReadInputs(const std::string& path, std::vector<InputsRow>* rows, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": " + std::strerror(errno);
    return false;
  }
  std::string line;
  std::string expected_header = InputsHeaderLine();
  expected_header.pop_back();  // getline drops the '\n'
  if (!std::getline(in, line) || line != expected_header) {
    *error = path + ":1: the header is not '" + expected_header + "'";
    return false;
  }
  rows->clear();
  for (long long number = 2; std::getline(in, line); ++number) {
    InputsRow row;
    std::string bad;
    if (!ParseInputsRow(line, &row, &bad)) {
      *error = path + ":" + std::to_string(number) + ": " + bad;
      return false;
    }
    rows->push_back(row);
  }
  return true;
}

}  // namespace roadrig::monitor
