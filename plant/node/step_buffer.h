#pragma once
// Samples by exchange step, for the lockstep plant (docs/model.md 10): the plant consumes inputs by
// step number, never by "latest", so whatever order and timing the network delivers, step k
// integrates with the samples of k and k+1. A fixed window of steps, allocated once: real-time
// safe after construction.

#include <cstdint>
#include <vector>

namespace roadrig::plant_node {

/// What Put did with a sample.
enum class Admission {
  kStored,     ///< kept for its step
  kDuplicate,  ///< its step is already held: the first one stays (counted, never integrated)
  kStale,      ///< its step was already consumed (a step from the past)
  kTooFar,     ///< beyond the window (a step from the far future)
};

/// Holds the samples of steps [first, first + window).
template <class T>
class StepBuffer {
 public:
  explicit StepBuffer(std::uint64_t window) : slots_(window), held_(window, false) {}

  Admission Put(std::uint64_t step, const T& sample) {
    if (step < first_) return Admission::kStale;
    if (step - first_ >= slots_.size()) return Admission::kTooFar;
    const std::size_t i = Slot(step);
    if (held_[i]) return Admission::kDuplicate;
    slots_[i] = sample;
    held_[i] = true;
    return Admission::kStored;
  }

  /// The sample of `step`, or nullptr while it has not arrived (or is outside the window).
  const T* Get(std::uint64_t step) const {
    if (step < first_ || step - first_ >= slots_.size()) return nullptr;
    const std::size_t i = Slot(step);
    return held_[i] ? &slots_[i] : nullptr;
  }

  /// Forgets the sample of `step` (in the window): a later Put stores anew.
  void Drop(std::uint64_t step) {
    if (step >= first_ && step - first_ < slots_.size()) held_[Slot(step)] = false;
  }
  /// Drops every step before `step` (consumed); later Puts of them are stale.
  void ReleaseBefore(std::uint64_t step) {
    while (first_ < step) {
      held_[Slot(first_)] = false;
      ++first_;
    }
  }

  std::uint64_t first() const { return first_; }
  std::uint64_t window() const { return slots_.size(); }

 private:
  std::size_t Slot(std::uint64_t step) const {
    return static_cast<std::size_t>(step % slots_.size());
  }
  std::vector<T> slots_;
  std::vector<bool> held_;
  std::uint64_t first_ = 0;
};

}  // namespace roadrig::plant_node
