#include "monitor/core/trace_writer.h"

#include <cerrno>
#include <cstring>

namespace roadrig::monitor {

const std::array<const char*, kTraceColumns> kTraceHeader = {
    "t",     "X",   "Y",   "z",    "phi",    "theta", "psi",    "z1",     "z2",     "z3",
    "gam",   "v",   "zd",  "phid", "thetad", "r",     "z1d",    "z2d",    "z3d",    "gamd",
    "delta", "u1",  "u2",  "u3",   "u4",     "ay",    "ay_s",   "zdd",    "Fz1",    "Fz2",
    "Fz3",   "Fz4", "Fy1", "Fy2",  "Fy3",    "Fy4",   "alpha1", "alpha2", "alpha3", "alpha4",
    "Mz1",   "Mz2", "Mz3", "Mz4",  "s1",     "s2"};

TraceWriter::~TraceWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

bool TraceWriter::Open(const std::string& path, bool flush_rows, std::string* error) {
  path_ = path;
  flush_rows_ = flush_rows;
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    *error = path + ": " + std::strerror(errno);
    return false;
  }
  for (int i = 0; i < kTraceColumns; ++i) {
    std::fputs(kTraceHeader[static_cast<std::size_t>(i)], file_);
    std::fputc(i + 1 < kTraceColumns ? ',' : '\n', file_);
  }
  if (flush_rows_) std::fflush(file_);
  return true;
}

bool TraceWriter::Write(const TraceValues& row) {
  for (int i = 0; i < kTraceColumns; ++i) {
    std::fprintf(file_, i + 1 < kTraceColumns ? "%.17g," : "%.17g\n",
                 row[static_cast<std::size_t>(i)]);
  }
  ++rows_;
  if (flush_rows_) std::fflush(file_);
  return std::ferror(file_) == 0;
}

bool TraceWriter::Close(std::string* error) {
  if (file_ == nullptr) return true;
  const bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) {
    *error = path_ + ": write failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

std::string FormatDouble(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace roadrig::monitor
