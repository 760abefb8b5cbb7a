#pragma once
// The clock seam of the runtime: every loop of a role reads time and sleeps through a Clock, so
// that the same code runs on the wall clock in a process and on a simulated clock in a test
// (runtime/memory_bus.h), where ten simulated seconds take milliseconds and no load can starve a
// deadline.

#include <chrono>

namespace roadrig::runtime {

/// Time points of every clock share the steady clock's type; a simulated clock starts at its own
/// epoch. Only differences and comparisons mean anything.
using TimePoint = std::chrono::steady_clock::time_point;

/// A monotonic clock.
class Clock {
 public:
  virtual ~Clock() = default;
  /// Now. Real-time safe.
  virtual TimePoint Now() const = 0;
  /// Blocks until `deadline` (absolute); returns at once when it has passed. Real-time safe.
  virtual void SleepUntil(TimePoint deadline) = 0;
};

/// The wall clock of this host: CLOCK_MONOTONIC, and clock_nanosleep with TIMER_ABSTIME.
class WallClock final : public Clock {
 public:
  TimePoint Now() const override { return std::chrono::steady_clock::now(); }
  void SleepUntil(TimePoint deadline) override;
};

}  // namespace roadrig::runtime
