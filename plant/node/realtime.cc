#include "plant/node/realtime.h"

namespace roadrig::plant_node {

runtime::SchedulingRequest PlantScheduling(const config::RealtimeSettings& s,
                                           bool normal_scheduler) {
  return runtime::RealtimeRequest(s.fifo_priority, s.lock_memory, s.cpus, normal_scheduler);
}

}  // namespace roadrig::plant_node
