#include "driver/node/driver_process.h"

#include <string>
#include <vector>

#include "runtime/log.h"
#include "runtime/process.h"
#include "runtime/scheduling.h"

namespace roadrig::driver_node {

int RunDriverNode(const node::NodeOptions& options, const DriverRun& run) {
  if (options.realtime && AnswersStates(run)) {
    // On the plant's critical path: each step waits for this answer. The plant's scheduling
    // (runtime/scheduling.h), before the participant so that its DDS threads inherit it.
    const runtime::SchedulingRequest sched =
        runtime::RealtimeRequest(0, false, {}, options.normal_scheduler);
    std::vector<std::string> warnings = runtime::ApplyScheduling(sched);
    for (const std::string& w : runtime::LockMemory(sched)) warnings.push_back(w);
    for (const std::string& w : warnings) log::Warn("driver: {}", w);
    log::Info("real time: {} (a closed-loop driver)", runtime::CurrentScheduling());
  }
  return runtime::RunRoleProcess(DriverRoleMaker(options, run), options, "roadrig driver");
}

}  // namespace roadrig::driver_node
