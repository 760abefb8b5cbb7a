#pragma once
// The run settings a scenario gives the plant process, one type per concept: the scenario layer
// fills them from its keys `input_policy` and `realtime` (scenario/scenario.cc, which validates
// them), the plant process takes them as they are. Plain structs, header only: no library to link,
// so that scenario/ and plant/node/ share them without depending on each other.

#include <cstdint>
#include <vector>

namespace roadrig::config {

/// What the plant does with an input sample that is not there by its deadline (real-time mode)
/// or is refused (not a number, out of the ranges below, a foreign run, a step from the past or
/// the far future): a bad sample is never integrated. Scenario key `input_policy`.
struct InputPolicy {
  bool hold = true;                    ///< on_missing: hold the last good sample; false: stop
  std::uint64_t max_held_steps = 250;  ///< consecutive held steps of one topic that stop the run
  double max_abs_delta_rad = 0.0;      ///< |road-wheel angle| beyond is out of range [rad]
  double max_abs_road_m = 0.0;         ///< |road height| beyond is out of range [m]
};

/// How the plant process runs in real-time mode (`--clock realtime`); each setting that is not
/// permitted on the machine is a warning, not an error. Scenario key `realtime`.
struct RealtimeSettings {
  double start_delay_s = 0.5;  ///< from the start announcement to the deadline of step 0 [s]
  bool lock_memory = false;    ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  int fifo_priority = 0;       ///< SCHED_FIFO at this priority (1..99); 0 leaves the scheduler
  std::vector<int> cpus;       ///< CPU affinity of the plant; empty leaves it
};

}  // namespace roadrig::config
