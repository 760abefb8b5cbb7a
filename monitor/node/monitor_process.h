#pragma once
// The monitor as a process (`roadrig monitor`): the monitor role on the Fast DDS bus.

#include "monitor/node/monitor_node.h"

namespace roadrig::monitor_node {

/// Runs the monitor process. Exit codes: 0 done and complete, 1 failed or incomplete.
int RunMonitorNode(const node::NodeOptions& options, const MonitorRun& run);

}  // namespace roadrig::monitor_node
