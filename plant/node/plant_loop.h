#pragma once
// What the three parts of the plant's loop share (InputAdmission, PlantAccount and
// StatePublisher, composed by the plant role in plant_node.cc): the run they serve, the run
// events and input resolutions they tell one another through the role, and the loop's log lines.
// A line is plain data, formatted on the log's own thread (runtime/deferred_log.h), so that the
// real-time loop neither formats nor allocates to log; RateLimit keeps a flood of one kind out.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "plant/node/adapters.h"
#include "plant/node/plant_node.h"
#include "runtime/clock.h"
#include "runtime/deferred_log.h"
#include "runtime/node_common.h"

namespace roadrig::plant_node {

/// The run a part of the plant's loop serves. Each part keeps the references: `options` and
/// `run` must outlive it.
struct LoopSettings {
  const node::NodeOptions& options;  ///< the run id, --clock realtime, the peer timeout
  const PlantRun& run;               ///< the model, the exchange grid, the input policy
  std::int64_t exchange_step_ns;     ///< run.exchange_step_s in integer nanoseconds
};

/// An event of the run that a part of the loop noticed, for the account (PlantAccount::Event).
struct LoopEvent {
  msg::EventKind kind = msg::kEventNone;
  msg::Role role = msg::kRoleNone;  ///< the peer it concerns (kRoleNone: none)
  const char* what = "";            ///< static text, but for the policy's stop (the run's error)
};

/// How the inputs of the step last resolved came to be (InputAdmission::resolution), for the
/// account (PlantAccount::NoteInputs): the holds under way and who sent what is integrated.
struct InputResolution {
  std::uint64_t road_hold_run = 0;    ///< consecutive road steps held (0: its own sample)
  std::uint64_t driver_hold_run = 0;  ///< consecutive driver steps held
  /// The senders (runtime::SampleInfo::participant) of the samples integrated (a held step's:
  /// the sample held); 0 before any.
  std::uint64_t road_origin = 0;
  std::uint64_t driver_origin = 0;
  std::uint32_t driver_strength = 0;  ///< the ownership strength of the driver command
};

/// A line of the plant's loop as plain data (LoopLog::Post).
struct LoopLine {
  enum Kind : std::uint8_t {
    kMissed,         // a deadline missed: `number` microseconds late
    kHeld,           // `topic` began to be held
    kForeignRun,     // a sample of run `run_id`
    kLateArrival,    // a sample of a step already held
    kSwitchArrival,  // a new owner's sample of a step integrated from the one before
    kRefused,        // `refusal`
    kFromThePast,    // a step before `due`
    kBeyondWindow,   // a step beyond the window
    kPeer,           // a peer event: `topic` is its text, `number` the wall clock (ns)
    kUnadmitted,     // a sample from a writer of participant `number` the plant did not admit
    kConflict,       // a second, different sample of a step
  };
  Kind kind = kMissed;
  const char* topic = "";  // static text
  std::uint64_t step = 0;
  std::uint64_t due = 0;
  std::int64_t number = 0;
  std::uint64_t suppressed = 0;  // lines like it left out before it
  Refusal refusal;
  std::array<char, 33> run_id{};
};

/// At most 5 lines of one kind, then one a second with the number left out, so that a peer
/// sending garbage at 1 kHz cannot flood the log (or the plant's time). Real-time safe.
class RateLimit {
 public:
  /// Whether a line is due now; if so, `line->suppressed` is how many were left out before it.
  bool Due(runtime::TimePoint now, LoopLine* line) {
    if (printed_ < 5 || now - last_ >= std::chrono::seconds(1)) {
      last_ = now;
      line->suppressed = suppressed_;
      suppressed_ = 0;
      ++printed_;
      return true;
    }
    ++suppressed_;
    return false;
  }

 private:
  std::uint64_t printed_ = 0;
  std::uint64_t suppressed_ = 0;
  runtime::TimePoint last_;
};

/// The log of the plant's loop: its lines posted as LoopLine records, written to the process log
/// (runtime/log.h) by a thread of its own, started here and ended by the destructor once every
/// line posted is written.
class LoopLog {
 public:
  /// `run_id`: this run's, named by the line of a sample of another run.
  explicit LoopLog(std::string run_id);
  LoopLog(const LoopLog&) = delete;
  LoopLog& operator=(const LoopLog&) = delete;

  /// From the loop's thread: real-time safe (never formats, allocates or blocks).
  void Post(const LoopLine& line) noexcept { log_.Post(line); }
  /// Waits until every line posted so far is written.
  void Drain() { log_.Drain(); }

 private:
  std::string run_id_;
  // Last: destroyed first, writing what is left while the run id exists.
  log::DeferredLog<LoopLine, std::function<void(const LoopLine&, std::uint64_t)>> log_;
};

}  // namespace roadrig::plant_node
