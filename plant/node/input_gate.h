#pragma once
// The plant's gate for one input topic (road or driver): samples by step number into a fixed
// window (StepBuffer), refused samples counted by kind and never integrated, and the policy for a
// step whose sample is not there when the plant needs it: hold the last good sample (its age
// counted) up to a number of consecutive steps, or stop. Pure: no DDS entities, no clock; allocated
// once.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "plant/config/run_settings.h"
#include "plant/node/step_buffer.h"
#include "runtime/refused_kinds.h"

namespace roadrig::plant_node {

/// Kinds of refused samples (msg::kBad*), counted by index.
using node::kBadKinds;

/// One topic's counts over a run.
struct GateCounts {
  std::uint64_t late = 0;      ///< steps whose sample was not there at the deadline
  std::uint64_t held = 0;      ///< steps integrated with the last good sample
  std::uint64_t max_hold = 0;  ///< the longest run of consecutive held steps
  std::uint64_t duplicates = 0;
  std::uint64_t late_arrivals = 0;  ///< samples that came after their step was held, or a new
                                    ///< owner's for steps already integrated (not bad)
  std::uint64_t first_held = 0;     ///< step + 1 of the first held step; 0: none
  std::uint64_t conflicts = 0;      ///< steps with two different samples (none integrated)
  std::array<std::uint64_t, kBadKinds> bad{};
  std::uint64_t BadTotal() const {
    std::uint64_t n = 0;
    for (const std::uint64_t b : bad) n += b;
    return n;
  }
};

/// What became of a sample offered to an input gate (InputGate::Offer).
struct Offered {
  enum class Outcome {
    kStored,       ///< stored for its step, or a duplicate of what is stored (not bad)
    kRefused,      ///< refused as `refused_as`, never integrated
    kLateArrival,  ///< the sample of a step that was held, or a new owner's for a step done
    kConflict,     ///< a second, different sample of a step: neither is integrated
  };
  Outcome outcome = Outcome::kStored;
  /// With kRefused: the kind it was refused as (a msg::kBad* index).
  std::uint32_t refused_as = 0;

  static constexpr Offered Stored() { return {}; }
  static constexpr Offered Refused(std::uint32_t kind) { return {Outcome::kRefused, kind}; }
  static constexpr Offered LateArrival() { return {Outcome::kLateArrival, 0}; }
  static constexpr Offered Conflict() { return {Outcome::kConflict, 0}; }
  friend bool operator==(const Offered&, const Offered&) = default;
};

template <class Sample>
class InputGate {
 public:
  /// `policy`: what to do with a step whose sample is missing or was refused (its `hold` and
  /// `max_held_steps`; the value ranges are CheckValues').
  /// `conflicts`: two different samples of one step are a conflict (the road: one writer, no
  /// ownership), not a duplicate; under ownership (the driver) the owner's is taken.
  InputGate(const char* topic, std::uint64_t window, const config::InputPolicy& policy,
            bool conflicts = false)
      : topic_(topic),
        policy_(policy),
        samples_(window),
        refused_(window),
        conflicted_(window),
        origins_(window),
        conflicts_matter_(conflicts),
        held_steps_(window, 0) {}

  /// A sample whose values were checked (`refused_kind` a kBad* index, -1 when fine), for
  /// `step`. A refused sample of a step inside the window marks the step as refused, so that the
  /// policy applies to it at once. A second, different sample of a step not yet integrated is a
  /// conflict: neither is integrated (the step is refused, the policy covers it), counted as a
  /// conflict. Returns what became of it. `origin`: who sent it (runtime::SampleInfo::participant),
  /// told by last_origin() once the sample is integrated. `switching`: it comes from another sender
  /// than the last integrated one's, under ownership (a driver taking over, or the driver a person
  /// hands back to): its samples for steps already integrated are the switch's, late arrivals, not
  /// refused.
  Offered Offer(std::uint64_t step, const Sample& sample, int refused_kind,
                std::uint64_t origin = 0, bool switching = false) {
    if (refused_kind >= 0) {
      ++counts_.bad[static_cast<std::size_t>(refused_kind)];
      if (step >= samples_.first() && step - samples_.first() < samples_.window()) {
        refused_.Put(step, 1);
      }
      return Offered::Refused(static_cast<std::uint32_t>(refused_kind));
    }
    if (conflicts_matter_ && conflicted_.Get(step) != nullptr) return Offered::Conflict();
    switch (samples_.Put(step, sample)) {
      case Admission::kStored:
        origins_.Put(step, origin);
        return Offered::Stored();
      case Admission::kDuplicate:
        if (conflicts_matter_ && !(*samples_.Get(step) == sample)) {
          ++counts_.conflicts;
          samples_.Drop(step);
          origins_.Drop(step);
          conflicted_.Put(step, 1);
          refused_.Put(step, 1);
          return Offered::Conflict();
        }
        ++counts_.duplicates;
        return Offered::Stored();
      case Admission::kStale:
        if (step + kRecent > samples_.first() && recent_step_[step % kRecent] == step + 1 &&
            recent_[step % kRecent] == sample) {
          ++counts_.duplicates;  // a re-send of a step just consumed (idl: driver re-sends)
          return Offered::Stored();
        }
        // A switch's samples: only those within a window of the steps integrated (older
        // ones are from the past whoever sent them).
        if (held_steps_[step % held_steps_.size()] == step + 1 ||
            (switching && step + samples_.window() >= samples_.first())) {
          ++counts_.late_arrivals;  // already counted late when its step was held, or a switch's
          return Offered::LateArrival();
        }
        ++counts_.bad[msg::kBadPast];
        return Offered::Refused(msg::kBadPast);
      case Admission::kTooFar:
        ++counts_.bad[msg::kBadFuture];
        return Offered::Refused(msg::kBadFuture);
    }
    return Offered::Stored();
  }
  /// A sample of another run (its step means nothing here).
  void OfferForeign() { ++counts_.bad[msg::kBadRunId]; }
  /// A sample from a writer the plant did not admit (never integrated, whatever it says).
  void OfferUnadmitted() { ++counts_.bad[msg::kBadForeign]; }

  /// True when `step` has its sample or it was refused (the plant need not wait for it).
  bool Decided(std::uint64_t step) const {
    return samples_.Get(step) != nullptr || refused_.Get(step) != nullptr;
  }
  bool Has(std::uint64_t step) const { return samples_.Get(step) != nullptr; }

  /// The sample to integrate at `step`: its own, or by the policy the last good one (a default
  /// sample before any), counted. `late`: the step's deadline passed without it (real time).
  /// False with `error` when the policy stops the run. Steps before `step` are released.
  bool Resolve(std::uint64_t step, bool late, Sample* out, std::string* error) {
    if (const Sample* s = samples_.Get(step)) {
      last_ = *s;
      const std::uint64_t* origin = origins_.Get(step);
      last_origin_ = origin != nullptr ? *origin : 0;
      hold_run_ = 0;
      recent_[step % kRecent] = *s;
      recent_step_[step % kRecent] = step + 1;
    } else {
      const bool refused = refused_.Get(step) != nullptr;
      if (!refused && late) ++counts_.late;
      ++counts_.held;
      if (counts_.first_held == 0) counts_.first_held = step + 1;
      held_steps_[step % held_steps_.size()] = step + 1;
      ++hold_run_;
      if (hold_run_ > counts_.max_hold) counts_.max_hold = hold_run_;
      if (!policy_.hold) {
        *error = topic_ + ": step " + std::to_string(step) + ": " +
                 (refused ? "its sample was refused" : "no sample by its deadline") +
                 "; the input policy (on_missing: stop) ends the run";
        return false;
      }
      if (hold_run_ > policy_.max_held_steps) {
        *error = topic_ + ": " + std::to_string(hold_run_) + " steps held in a row (to step " +
                 std::to_string(step) + "), more than max_held_steps " +
                 std::to_string(policy_.max_held_steps) + "; the input policy ends the run";
        return false;
      }
    }
    *out = last_;
    samples_.ReleaseBefore(step + 1);
    refused_.ReleaseBefore(step + 1);
    conflicted_.ReleaseBefore(step + 1);
    origins_.ReleaseBefore(step + 1);
    return true;
  }

  /// Who sent the sample the last Resolve gave (a held step's: the sample held); 0 before any.
  std::uint64_t last_origin() const { return last_origin_; }

  /// Consecutive steps held up to the last Resolve (0: the last step had its own sample).
  std::uint64_t hold_run() const { return hold_run_; }
  const GateCounts& counts() const { return counts_; }
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
  config::InputPolicy policy_;
  StepBuffer<Sample> samples_;
  StepBuffer<char> refused_;
  StepBuffer<char> conflicted_;        // steps whose samples conflicted: later copies are not taken
  StepBuffer<std::uint64_t> origins_;  // who sent each stored sample
  bool conflicts_matter_ = false;
  std::vector<std::uint64_t> held_steps_;  // step + 1 of the held steps, by step % window
  // The samples of the last steps consumed: a copy sent again (a driver that heard no state for
  // a while re-sends its newest command) is a duplicate, not a sample from the past.
  static constexpr std::uint64_t kRecent = 16;
  std::array<Sample, kRecent> recent_{};
  std::array<std::uint64_t, kRecent> recent_step_{};
  Sample last_{};
  std::uint64_t last_origin_ = 0;
  std::uint64_t hold_run_ = 0;
  GateCounts counts_;
};

}  // namespace roadrig::plant_node
