#include "plant/node/realtime.h"

#include <time.h>

namespace roadrig::plant_node {

runtime::SchedulingRequest PlantScheduling(const config::RealtimeSettings& s,
                                           bool normal_scheduler) {
  return runtime::RealtimeRequest(s.fifo_priority, s.lock_memory, s.cpus, normal_scheduler);
}

std::chrono::nanoseconds DeadlineClock::SleepUntil(std::uint64_t k, bool* missed) const {
  const auto deadline = Deadline(k);
  *missed = clock_->Now() > deadline;
  if (!*missed) clock_->SleepUntil(deadline);
  return clock_->Now() - deadline;
}

}  // namespace roadrig::plant_node
