#pragma once
// The plant's account of its run: the events (a peer lost or back, the policy's stop; the holds
// that began, counted), the owners of the driver topic as integrated, the processes whose
// samples it integrated, the lateness of its deadlines and the time it took to publish a state.
// What the PlantReport says at the end (or at a failure), with the input gates' counts, and what
// the plant's status adds to the common fields. Fixed-size, allocated once: a note formats and
// allocates nothing (a rare event is published on the status topic at once; the policy's stop
// writes the run's error line at once).

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>

#include "idl/roadrig.h"
#include "plant/node/input_gate.h"
#include "plant/node/plant_loop.h"
#include "runtime/clock.h"
#include "runtime/histogram.h"
#include "runtime/status.h"

namespace roadrig::plant_node {

/// The plant's account of one run (see above); one thread (the loop's) uses it.
class PlantAccount {
 public:
  /// `clock`: the loop's (events and rate limits); `status`: the plant's status topic (an event
  /// is published at once; its compute times go into the report); `log`: the loop's lines. All
  /// must outlive the account.
  PlantAccount(const LoopSettings& settings, const runtime::Clock* clock,
               node::StatusReporter* status, LoopLog* log);

  /// What the process of `participant` said it is, for the report's sources
  /// (node::Control::Identify); without it, every source is "unknown".
  void IdentifyWith(
      std::function<bool(std::uint64_t participant, msg::Role role, msg::InputSource*)> f) {
    identify_ = std::move(f);
  }

  /// An event at `step`. A hold that began is counted and logged at a limited rate, not kept; any
  /// other is kept (the first 32), logged with the wall clock and published on the status topic
  /// at once; the policy's stop writes its line (the run's error) before it returns.
  void Event(std::uint64_t step, const LoopEvent& event);

  /// The inputs of `step` as resolved (InputAdmission::resolution): the holds that began there
  /// (events), a new owner of the driver topic, a new road process.
  void NoteInputs(std::uint64_t step, const InputResolution& resolution);

  /// Real time: how long after its deadline the loop ran again at a step.
  void NoteLateness(std::chrono::nanoseconds late) { lateness_.Add(late); }
  /// Real time: the deadline of `step` had passed before the loop slept (`late`: its lateness),
  /// counted and logged at a limited rate.
  void NoteMiss(std::uint64_t step, std::chrono::nanoseconds late);
  /// How long publishing a step's state (and its progress) took.
  void NotePublish(std::chrono::nanoseconds took) { publish_.Add(took); }

  /// The account of the run up to `step`, with the input gates' counts of the road and the driver.
  msg::PlantReport Report(std::uint64_t step, const GateCounts& road,
                          const GateCounts& driver) const;
  /// The plant's fields of its status (node::StatusReporter::SetExtra), with the gates' counts.
  void FillStatus(const GateCounts& road, const GateCounts& driver, msg::ProcessStatus* s) const;

  /// The lateness of the deadlines, the time to publish a state, the deadlines missed.
  const node::DurationHistogram& lateness() const { return lateness_; }
  const node::DurationHistogram& publish() const { return publish_; }
  std::uint64_t misses() const { return misses_; }

 private:
  void NoteDriverOwner(std::uint64_t step, std::uint32_t strength, std::uint64_t origin);
  std::uint32_t SourceIndex(std::uint64_t origin, msg::Role role);

  const LoopSettings settings_;
  const runtime::Clock* clock_;
  node::StatusReporter* status_;
  LoopLog* log_;
  node::DurationHistogram lateness_;
  node::DurationHistogram publish_;  // publishing the state of a step (and its progress)
  std::uint64_t misses_ = 0;
  RateLimit miss_limit_;
  RateLimit hold_limit_;
  std::array<msg::RunEvent, 32> events_{};
  std::uint64_t event_count_ = 0;
  std::uint64_t hold_starts_ = 0;
  msg::RunEvent last_event_;
  std::array<msg::DriverOwner, 32> owners_{};
  std::uint64_t owner_changes_ = 0;
  std::uint32_t owner_strength_ = 0;
  std::uint64_t owner_origin_ = 0;
  std::uint64_t road_origin_ = ~std::uint64_t{0};  // none yet: the first road is noted
  std::array<msg::InputSource, 8> sources_{};
  std::array<std::uint64_t, 8> source_origins_{};
  std::size_t source_count_ = 0;
  std::function<bool(std::uint64_t, msg::Role, msg::InputSource*)> identify_;
};

}  // namespace roadrig::plant_node
