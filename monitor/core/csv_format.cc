#include "monitor/core/csv_format.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace roadrig::monitor {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

bool ParseCsvNumber(const std::string& cell, double* value, std::string* why) {
  // strtod alone skips leading blanks and stops at the first character it cannot use; the whole
  // cell must be the number (a NUL inside it is not the end of the cell).
  if (cell.empty() || std::isspace(static_cast<unsigned char>(cell[0])) != 0 ||
      cell.find('\0') != std::string::npos) {
    *why = "not a number";
    return false;
  }
  // Decimal notation only: strtod also reads hexadecimal ("0x10" as 16, "0x1p4").
  const std::size_t digits = cell[0] == '+' || cell[0] == '-' ? 1 : 0;
  if (cell.size() > digits + 1 && cell[digits] == '0' &&
      (cell[digits + 1] == 'x' || cell[digits + 1] == 'X')) {
    *why = "not a decimal number";
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) {
    *why = "not a number";
    return false;
  }
  if (!std::isfinite(v)) {
    *why = errno == ERANGE ? "out of range" : "not a finite number";
    return false;
  }
  // ERANGE with a finite result is an underflow: a subnormal or zero, which is the value.
  *value = v;
  return true;
}

std::string CsvHeaderLine(std::span<const char* const> header) {
  std::string line;
  for (std::size_t i = 0; i < header.size(); ++i) {
    line += header[i];
    line += i + 1 < header.size() ? ',' : '\n';
  }
  return line;
}

void AppendDouble(double value, std::string* out) {
  // std::to_chars with a precision is printf's %.17g, digit for digit (the C locale).
  char text[32];
  const std::to_chars_result r =
      std::to_chars(text, text + sizeof text, value, std::chars_format::general, 17);
  out->append(text, r.ptr);
}

void AppendCsvRow(std::span<const double> values, std::string* out) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    AppendDouble(values[i], out);
    *out += i + 1 < values.size() ? ',' : '\n';
  }
}

void AppendCsvRow(std::uint64_t step, std::span<const double> values, std::string* out) {
  char text[24];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, step);
  out->append(text, r.ptr);
  *out += values.empty() ? '\n' : ',';
  AppendCsvRow(values, out);
}

std::string FormatDouble(double value) {
  std::string text;
  AppendDouble(value, &text);
  return text;
}

}  // namespace roadrig::monitor
