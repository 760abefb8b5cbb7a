#include "plant/node/realtime.h"

#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>

#include <cerrno>
#include <cstring>

namespace roadrig::plant_node {

std::vector<std::string> LockMemory(const config::RealtimeSettings& s) {
  std::vector<std::string> warnings;
  if (s.lock_memory && ::mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warnings.push_back(std::string("realtime.lock_memory: mlockall failed (") +
                       std::strerror(errno) + "); memory stays pageable");
  }
  return warnings;
}

std::vector<std::string> ApplySchedulingSettings(const config::RealtimeSettings& s) {
  std::vector<std::string> warnings;
  // Always: the kernel may otherwise wake a normal thread's timed sleep up to 50 us late (its
  // default timer slack), which would be most of the lateness measured here.
  if (::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) != 0) {
    warnings.push_back(std::string("timer slack: prctl failed (") + std::strerror(errno) + ")");
  }
  if (!s.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (const int cpu : s.cpus) {
      if (cpu >= 0 && cpu < CPU_SETSIZE) CPU_SET(cpu, &set);
    }
    if (::sched_setaffinity(0, sizeof set, &set) != 0) {
      warnings.push_back(std::string("realtime.cpus: sched_setaffinity failed (") +
                         std::strerror(errno) + "); the plant runs on any CPU");
    }
  }
  if (s.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = s.fifo_priority;
    // This thread, and the threads it creates after (the participant's).
    if (::sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      warnings.push_back("realtime.fifo_priority: SCHED_FIFO " + std::to_string(s.fifo_priority) +
                         " not permitted (" + std::strerror(errno) +
                         "); the normal scheduler stays");
    }
  }
  return warnings;
}

std::chrono::nanoseconds DeadlineClock::SleepUntil(std::uint64_t k, bool* missed) const {
  const auto deadline = Deadline(k);
  *missed = clock_->Now() > deadline;
  if (!*missed) clock_->SleepUntil(deadline);
  return clock_->Now() - deadline;
}

}  // namespace roadrig::plant_node
