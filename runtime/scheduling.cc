#include "runtime/scheduling.h"

#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace roadrig::runtime {
namespace {

std::atomic<bool> g_memory_locked{false};  // by LockMemory, for CurrentScheduling

}  // namespace

SchedulingRequest RealtimeRequest(int scenario_priority, bool scenario_lock_memory,
                                  const std::vector<int>& cpus, bool normal_scheduler) {
  SchedulingRequest r;
  r.cpus = cpus;
  if (scenario_priority > 0) {
    r.fifo_priority = scenario_priority;
    r.priority_key = "realtime.fifo_priority";
  } else if (!normal_scheduler) {
    r.fifo_priority = kDefaultFifoPriority;
  }
  r.lock_memory = scenario_lock_memory || !normal_scheduler;
  return r;
}

std::vector<std::string> ApplyScheduling(const SchedulingRequest& r) {
  std::vector<std::string> warnings;
  // Always: the kernel may otherwise wake a normal thread's timed sleep up to 50 us late (its
  // default timer slack), which would be most of the lateness measured here.
  if (::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) != 0) {
    warnings.push_back(std::string("timer slack: prctl failed (") + std::strerror(errno) + ")");
  }
  if (!r.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (const int cpu : r.cpus) {
      if (cpu >= 0 && cpu < CPU_SETSIZE) CPU_SET(cpu, &set);
    }
    if (::sched_setaffinity(0, sizeof set, &set) != 0) {
      warnings.push_back(std::string("realtime.cpus: sched_setaffinity failed (") +
                         std::strerror(errno) + "); the process runs on any CPU");
    }
  }
  if (r.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = r.fifo_priority;
    // This thread, and the threads it creates after (the participant's).
    if (::sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      const std::string why = std::strerror(errno);
      if (r.priority_key.empty()) {
        warnings.push_back(
            "real time: SCHED_FIFO " + std::to_string(r.fifo_priority) +
            " (the default) not permitted (" + why +
            "); the normal scheduler stays, and steps will miss their deadlines when the "
            "machine is busy. Give the process CAP_SYS_NICE (or an rtprio limit, "
            "/etc/security/limits.conf), or pass --normal-scheduler to choose it");
      } else {
        warnings.push_back(r.priority_key + ": SCHED_FIFO " + std::to_string(r.fifo_priority) +
                           " not permitted (" + why + "); the normal scheduler stays");
      }
    }
  }
  return warnings;
}

std::vector<std::string> LockMemory(const SchedulingRequest& r) {
  std::vector<std::string> warnings;
  if (!r.lock_memory) return warnings;
  rlimit limit{};
  const bool unlimited =
      ::getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY;
  if (::geteuid() != 0 && !unlimited) {
    warnings.push_back("real time: memory not locked: RLIMIT_MEMLOCK is " +
                       std::to_string(limit.rlim_cur / 1024) +
                       " KiB (ulimit -l), and a lock under a finite limit makes later "
                       "allocations fail; memory stays pageable (set memlock unlimited for "
                       "this user, or run as root)");
    return warnings;
  }
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warnings.push_back(std::string("real time: mlockall failed (") + std::strerror(errno) +
                       "); memory stays pageable");
  } else {
    g_memory_locked = true;
  }
  return warnings;
}

std::string CurrentScheduling() {
  sched_param param{};
  const int policy = ::sched_getscheduler(0);
  std::string text = "the normal scheduler";
  if (policy == SCHED_FIFO && ::sched_getparam(0, &param) == 0) {
    text = "SCHED_FIFO " + std::to_string(param.sched_priority);
  }
  return text + (g_memory_locked.load() ? ", memory locked" : ", memory pageable");
}

}  // namespace roadrig::runtime
