#pragma once
// The monitor process (`roadrig monitor`): records the state topic into trace.csv (the one
// trace writer of `roadrig run`, flushed row by row) and, at the end, the plant's metrics.

#include <functional>
#include <string>

#include "idl/producer.h"
#include "idl/roadrig.h"

namespace roadrig::monitor_node {

/// What the monitor writes where.
struct MonitorRun {
  node::ExchangeGrid grid;
  std::string parameter_hash;
  long long exchange_steps_per_row = 1;  ///< output interval / exchange step
  std::string trace_path;
  /// Where the last status of every process goes (status.json beside the trace).
  std::string status_path;
  /// Writes the summary from the plant's metrics and the trace's SHA-256; false on failure.
  std::function<bool(const msg::RunMetrics& metrics, const std::string& trace_sha256)> summary;
  std::function<std::string(const std::string& path)> sha256_of_file;
};

/// Runs the monitor process. Exit codes: 0 done and complete, 1 failed or incomplete.
int RunMonitorNode(const node::NodeOptions& options, const MonitorRun& run);

}  // namespace roadrig::monitor_node
