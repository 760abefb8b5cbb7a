#pragma once
// The text of a CSV file of numbers as roadrig's recordings write them: one header line, then
// rows of doubles with 17 significant digits (%.17g, so that every value round-trips exactly),
// optionally led by an integer step. Pure: formats and splits text; the files themselves are
// monitor/recording's.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace roadrig::monitor {

/// The cells of one line of such a file, split at commas (numbers only: no quoting).
std::vector<std::string> SplitCsvLine(const std::string& line);

/// A cell that is one finite number and nothing else ("2", "-0.5", "1e-320", "0x1p-3"; not "",
/// " 2", "2 garbage", "0.5abc", "2.5.3e9", "nan", "inf", "1e999"): the one rule of every CSV the
/// project reads. False with `why` ("not a number", "out of range").
bool ParseCsvNumber(const std::string& cell, double* value, std::string* why);

/// The header line: the names joined by commas, then '\n'.
std::string CsvHeaderLine(std::span<const char* const> header);

/// Appends `value` as %.17g prints it ("0.10000000000000001", "-nan", "inf").
void AppendDouble(double value, std::string* out);

/// Appends one row of numbers, comma-separated, then '\n'. Allocates only when *out must grow.
void AppendCsvRow(std::span<const double> values, std::string* out);

/// Appends one row led by the integer `step`: "step,v1,...,vn\n" ("step\n" with no values).
void AppendCsvRow(std::uint64_t step, std::span<const double> values, std::string* out);

/// One double as the recordings write it (%.17g).
std::string FormatDouble(double value);

}  // namespace roadrig::monitor
