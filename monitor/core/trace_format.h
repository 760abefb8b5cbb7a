#pragma once
// The text of the trace file of docs/model.md Appendix B: one header line, one row per output
// interval, numbers with 17 significant digits so that a trace round-trips exactly. Pure; the
// one writer of trace.csv, for the in-process run and the monitor alike, is
// monitor/recording/trace_file.h.

#include <array>
#include <string>

#include "monitor/core/csv_format.h"

namespace roadrig::monitor {

/// Columns of trace.csv, in the order of Appendix B.
inline constexpr int kTraceColumns = 46;
extern const std::array<const char*, kTraceColumns> kTraceHeader;
using TraceValues = std::array<double, kTraceColumns>;

/// The header line of trace.csv, with its '\n'.
std::string TraceHeaderLine();

/// Appends one row of trace.csv, with its '\n'. Allocates only when *out must grow.
void AppendTraceRow(const TraceValues& row, std::string* out);

}  // namespace roadrig::monitor
