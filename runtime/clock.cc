#include "runtime/clock.h"

#include <time.h>

#include <cerrno>

namespace roadrig::runtime {

void WallClock::SleepUntil(TimePoint deadline) {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(deadline.time_since_epoch()).count();
  if (ns <= 0) return;
  const timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  // EINTR (a stop signal): sleep on; the caller checks its stop flag after every step.
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace roadrig::runtime
