#include "monitor/node/monitor_process.h"

#include "runtime/process.h"

namespace roadrig::monitor_node {

int RunMonitorNode(const node::NodeOptions& options, const MonitorRun& run) {
  return runtime::RunRoleProcess(MonitorRoleMaker(options, run), options, "roadrig monitor");
}

}  // namespace roadrig::monitor_node
