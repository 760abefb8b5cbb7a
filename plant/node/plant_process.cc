#include "plant/node/plant_process.h"

#include <string>

#include "plant/node/realtime.h"
#include "runtime/log.h"
#include "runtime/process.h"
#include "runtime/scheduling.h"

namespace roadrig::plant_node {

int RunPlantNode(const node::NodeOptions& options, const PlantRun& run) {
  if (options.realtime) {
    // Before the participant: its threads (receive, events, the liveliness keeper) inherit
    // SCHED_FIFO, so that the loop never waits on a lock held by a thread that a CPU hog has
    // preempted (with only the loop thread at SCHED_FIFO, a hog makes it miss deadlines by the
    // thousand a minute).
    const runtime::SchedulingRequest sched =
        PlantScheduling(run.realtime, options.normal_scheduler);
    for (const std::string& w : runtime::ApplyScheduling(sched)) log::Warn("{}", w);
  }
  return runtime::RunRoleProcess(PlantRoleMaker(options, run), options, "roadrig plant");
}

}  // namespace roadrig::plant_node
