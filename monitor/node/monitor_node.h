#pragma once
// The monitor process (`roadrig monitor`): records the state topic of a run and checks that it
// is complete (every step of 0..N once and in order), writes trace.csv and
// inputs.csv from the state topic (the trace writer of `roadrig run`, flushed row by row; the
// inputs as the plant integrated them, held or not) as the run goes, shows the run live, and at
// the end writes summary.json (the plant's metrics, its account, a "recording" section) and
// status.json. The recording is complete when the state topic is. The road and driver topics are
// not read here: the plant's report accounts for them (input_topics_complete), two deliveries a
// step fewer.
//
// A monitor that joins late (or is restarted) records from where it joined into part files,
// trace.from<K>.csv and inputs.from<K>.csv, and counts the steps before K as a gap: a run with
// any gap, duplicate or reordering is incomplete and the monitor exits 1.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "idl/roadrig.h"
#include "runtime/lifecycle.h"
#include "runtime/producer.h"

namespace roadrig::monitor_node {

/// What the monitor writes where.
struct MonitorRun {
  node::ExchangeGrid grid;
  std::string parameter_hash;
  long long exchange_steps_per_row = 1;  ///< output interval / exchange step
  double duration_s = 0.0;
  std::string out_dir;
  /// Writes summary.json from the plant's metrics, the trace's SHA-256, the recording section
  /// and the plant's account (monitor/node/records.h); false on failure.
  std::function<bool(const msg::RunMetrics& metrics, const std::string& trace_sha256,
                     const nlohmann::ordered_json& recording, const nlohmann::ordered_json& plant)>
      summary;
  std::function<std::string(const std::string& path)> sha256_of_file;
  /// The live view: off with `quiet`; else to `view_fd`, redrawn in place at most 10 times a
  /// second when it is a terminal, a plain line every second when it is not.
  bool quiet = false;
  int view_fd = 2;
};

/// The monitor role on `bus` (the process's Fast DDS bus, or an in-memory one in a test).
int RunMonitor(runtime::Joined* bus, const node::NodeOptions& options, const MonitorRun& run);

/// The same on the buses of `join`, joining again as a process does (runtime::RunRejoiningRole).
int RunMonitor(const runtime::BusJoiner& join, const node::NodeOptions& options,
               const MonitorRun& run);

/// The monitor role, made anew for each participant a process joins with
/// (runtime::RunRejoiningRole); the arguments must outlive the maker. A process runs it
/// with monitor/node/monitor_process.h.
runtime::RoleMaker MonitorRoleMaker(const node::NodeOptions& options, const MonitorRun& run);

}  // namespace roadrig::monitor_node
