#pragma once
// Real-time mode of the plant process: absolute deadlines on the monotonic clock (no drift: step
// k's deadline is start + k * exchange step, whatever the previous steps took) and the
// application of the process settings a real-time run may ask for (config::RealtimeSettings).

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "plant/config/run_settings.h"
#include "runtime/clock.h"

namespace roadrig::plant_node {

/// Applies the CPU affinity and SCHED_FIFO of `settings` to this thread and the threads it
/// creates after (and a timer slack of 1 ns, always); returns a warning for each one that is not
/// permitted (or not possible) here, which the run survives.
std::vector<std::string> ApplySchedulingSettings(const config::RealtimeSettings& settings);
/// Locks the process's memory when `settings` asks; a warning when it cannot.
std::vector<std::string> LockMemory(const config::RealtimeSettings& settings);

/// Step deadlines on a runtime::Clock (CLOCK_MONOTONIC in a process, simulated in a test).
class DeadlineClock {
 public:
  DeadlineClock(runtime::Clock* clock, runtime::TimePoint start, std::int64_t step_ns)
      : clock_(clock), start_(start), step_ns_(step_ns) {}
  /// Step k's absolute deadline.
  runtime::TimePoint Deadline(std::uint64_t k) const {
    return start_ + std::chrono::nanoseconds(static_cast<std::int64_t>(k) * step_ns_);
  }
  /// Sleeps (on the wall clock: clock_nanosleep, TIMER_ABSTIME) until step k's deadline, unless
  /// it has passed.
  /// Returns the lateness: how long after the deadline this thread runs again (>= 0), and sets
  /// `missed` when the deadline had passed before the call (the previous step's work overran).
  std::chrono::nanoseconds SleepUntil(std::uint64_t k, bool* missed) const;

 private:
  runtime::Clock* clock_;
  runtime::TimePoint start_;
  std::int64_t step_ns_;
};

}  // namespace roadrig::plant_node
