#pragma once
// The status topic of one process (ProcessStatus): its state, the steps of the exchange grid
// 0..N it has done (N + 1 at the end: every state published by the plant, every sample by a
// producer, every state recorded by the monitor) and the compute time of its steps, published on
// every change of state and at most twice a second in between, from the process's own loop (no
// thread). Transient local, so a monitor that joins late hears every process's last status.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "runtime/bus.h"
#include "runtime/histogram.h"
#include "runtime/process_context.h"

namespace roadrig::node {

/// ProcessStatus::state.
enum StatusState : std::uint32_t {
  kStatusConfigured = 1,  ///< a reporter's state before its first Set: never published
  kStatusReady = 2,
  kStatusRunning = 3,
  kStatusDone = 4,
  kStatusFailed = 5,
};

/// "configured", "ready", "running", "done", "failed" ("unknown" otherwise).
const char* StatusStateName(std::uint32_t state);

class StatusReporter {
 public:
  /// Makes the writer of the status topic and publishes nothing: a process's first status is
  /// the one its Activate sets (ready, at its start-up barrier), so that Configure announces
  /// nothing. Throws runtime::Error.
  static std::unique_ptr<StatusReporter> Create(runtime::Bus* bus, runtime::ProcessContext* process,
                                                msg::Role role, std::int64_t exchange_step_ns);
  /// Publishes `state` now.
  void Set(StatusState state);
  /// Publishes `state` with `steps_done` now.
  void Set(StatusState state, std::uint64_t steps_done) {
    steps_done_ = steps_done;
    Set(state);
  }
  /// The work of one step begins (compute time, not the wait for peers, is what is counted).
  void BeginStep() { begin_ = clock_->Now(); }
  /// The step's work ended and `steps_done` steps are done; publishes when 0.5 s has passed.
  void EndStep(std::uint64_t steps_done) {
    Measure(steps_done);
    Tick();
  }
  /// The first half of EndStep: counts the step's compute time, publishes nothing. A producer
  /// sends its sample first and then Ticks, so that the status never delays a sample.
  void Measure(std::uint64_t steps_done);
  /// Publishes when 0.5 s has passed since the last publication.
  void Tick();
  /// A sample that arrived too late for its step.
  void CountLate() { ++late_; }
  /// Fields beyond the common ones (the plant's real-time accounting), filled in before every
  /// publication.
  void SetExtra(std::function<void(msg::ProcessStatus*)> fill) { extra_ = std::move(fill); }
  /// Publishes now (a run event must not wait for the next half second).
  void PublishNow() { Publish(); }
  /// Blocks until the last status was acknowledged (before the process exits).
  void Flush() { writer_->Flush(std::chrono::milliseconds(500)); }
  const DurationHistogram& times() const { return times_; }

 private:
  StatusReporter() = default;
  void Publish();
  const runtime::Clock* clock_ = nullptr;
  std::unique_ptr<runtime::Writer<msg::ProcessStatus>> writer_;
  msg::Role role_ = msg::kRoleNone;
  std::int64_t step_ns_ = 0;
  std::string run_id_;
  StatusState state_ = kStatusConfigured;
  std::uint64_t steps_done_ = 0;
  std::uint64_t late_ = 0;
  DurationHistogram times_;
  std::function<void(msg::ProcessStatus*)> extra_;
  runtime::TimePoint begin_;
  runtime::TimePoint last_publish_;
};

}  // namespace roadrig::node
