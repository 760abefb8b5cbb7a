#include "monitor/core/trace_format.h"

namespace roadrig::monitor {

const std::array<const char*, kTraceColumns> kTraceHeader = {
    "t",     "X",   "Y",   "z",    "phi",    "theta", "psi",    "z1",     "z2",     "z3",
    "gam",   "v",   "zd",  "phid", "thetad", "r",     "z1d",    "z2d",    "z3d",    "gamd",
    "delta", "u1",  "u2",  "u3",   "u4",     "ay",    "ay_s",   "zdd",    "Fz1",    "Fz2",
    "Fz3",   "Fz4", "Fy1", "Fy2",  "Fy3",    "Fy4",   "alpha1", "alpha2", "alpha3", "alpha4",
    "Mz1",   "Mz2", "Mz3", "Mz4",  "s1",     "s2"};

std::string TraceHeaderLine() { return CsvHeaderLine(kTraceHeader); }

void AppendTraceRow(const TraceValues& row, std::string* out) { AppendCsvRow(row, out); }

}  // namespace roadrig::monitor
