#pragma once
// The scheduling a process on a real-time run's critical path asks of the machine: the plant, and
// a closed-loop driver (the plant waits for its answer every step). By default (`--clock
// realtime`) SCHED_FIFO at kDefaultFifoPriority and locked memory, where the machine permits;
// `--normal-scheduler` keeps the normal scheduler and pageable memory (docs/realtime.md).

#include <string>
#include <vector>

namespace roadrig::runtime {

/// The SCHED_FIFO priority of real time when the scenario does not name one: above the kernel's
/// threaded interrupt handlers' default (50), below its watchdogs (99).
inline constexpr int kDefaultFifoPriority = 80;

/// What one process asks for. `what` names it in the warnings ("the plant", "the driver").
struct SchedulingRequest {
  int fifo_priority = 0;     ///< 1..99: SCHED_FIFO at it; 0: the normal scheduler
  bool lock_memory = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  std::vector<int> cpus;     ///< CPU affinity; empty leaves it
  /// The scenario key that asked for the priority ("realtime.fifo_priority"), or "" when it is
  /// the real-time default: the warning names what to change.
  std::string priority_key;
};

/// The request of a real-time process on the critical path: the scenario's priority (0: the
/// default), memory locked, its CPUs; with `normal_scheduler` (--normal-scheduler) only what the
/// scenario asks for explicitly (a priority above 0, lock_memory true, CPUs).
SchedulingRequest RealtimeRequest(int scenario_priority, bool scenario_lock_memory,
                                  const std::vector<int>& cpus, bool normal_scheduler);

/// Applies the CPU affinity and SCHED_FIFO of `request` to this thread and the threads it creates
/// after (call it before the participant, so that the DDS threads inherit it), and a timer slack
/// of 1 ns always. Returns a warning for each setting the machine does not permit, which the run
/// survives.
std::vector<std::string> ApplyScheduling(const SchedulingRequest& request);

/// Locks the process's memory when `request` asks; a warning when it cannot. Only where the lock
/// cannot fail later: with CAP_IPC_LOCK (root) or an unlimited RLIMIT_MEMLOCK; under a finite
/// limit a later allocation past it would fail, so the memory stays pageable, with a warning.
std::vector<std::string> LockMemory(const SchedulingRequest& request);

/// What this process runs at, for the log: "SCHED_FIFO 80, memory locked" or "the normal
/// scheduler, memory pageable" (the policy as the kernel reports it).
std::string CurrentScheduling();

}  // namespace roadrig::runtime
