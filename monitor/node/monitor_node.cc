#include "monitor/node/monitor_node.h"

#include "monitor/node/monitor_role.h"
#include "runtime/lifecycle.h"

namespace roadrig::monitor_node {

int RunMonitor(runtime::Joined* bus, const node::NodeOptions& options, const MonitorRun& run) {
  MonitorRole role(options, run);
  return runtime::RunRole(&role, bus);
}

int RunMonitor(const runtime::BusJoiner& join, const node::NodeOptions& options,
               const MonitorRun& run) {
  return runtime::RunRejoiningRole(runtime::MakerOf<MonitorRole>(options, run), join);
}

runtime::RoleMaker MonitorRoleMaker(const node::NodeOptions& options, const MonitorRun& run) {
  return runtime::MakerOf<MonitorRole>(options, run);
}

}  // namespace roadrig::monitor_node
