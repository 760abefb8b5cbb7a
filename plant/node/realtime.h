#pragma once
// Real-time mode of the plant process: absolute deadlines (no drift: step k's deadline is start +
// k * exchange step, whatever the previous steps took). The scheduling it asks for is
// runtime/scheduling.h's.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "plant/config/run_settings.h"
#include "runtime/clock.h"
#include "runtime/scheduling.h"

namespace roadrig::plant_node {

/// The scheduling of the plant in real time: the scenario's settings (config::RealtimeSettings),
/// the defaults of runtime::RealtimeRequest where it names none.
runtime::SchedulingRequest PlantScheduling(const config::RealtimeSettings& settings,
                                           bool normal_scheduler);

/// Step deadlines: step k's is start + k * exchange step, whatever the steps before took
/// (runtime::RunRole sleeps to them: Role::Deadline).
class DeadlineClock {
 public:
  DeadlineClock(runtime::TimePoint start, std::int64_t step_ns)
      : start_(start), step_ns_(step_ns) {}
  /// Step k's absolute deadline.
  runtime::TimePoint Deadline(std::uint64_t k) const {
    return start_ + std::chrono::nanoseconds(static_cast<std::int64_t>(k) * step_ns_);
  }

 private:
  runtime::TimePoint start_;
  std::int64_t step_ns_;
};

}  // namespace roadrig::plant_node
