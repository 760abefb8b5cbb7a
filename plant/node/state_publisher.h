#pragma once
// The plant's state publishing: the VehicleState of every exchange step (the state, the inputs
// it used, its outputs), written under the back-pressure of its readers, and every progress
// interval the progress the producers pace themselves by; with it, the watch on the readers of
// the state topic (the monitors): a required one that vanished ends the run, an optional one
// that left is an event.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "idl/roadrig.h"
#include "plant/core/state.h"
#include "plant/integrator/input_source.h"
#include "plant/node/plant_loop.h"
#include "runtime/bus.h"
#include "runtime/process_context.h"

namespace roadrig::plant_node {

/// What became of a publication (StatePublisher). Anything but kOk ends the run; its message is
/// made once, when it happens.
enum class PublishStatus {
  kOk,              ///< published (or, StateReadersThere, the readers are there)
  kGaveUp,          ///< a write held up by back-pressure was given up (GiveUpWhen)
  kCannotWrite,     ///< the state could not be written: asked to stop, or its readers are gone
  kReaderVanished,  ///< fewer readers of the state topic than the run requires
};

/// The writers of the plant's state and progress (they must outlive the StatePublisher).
struct StateWriters {
  runtime::Writer<msg::VehicleState>* state = nullptr;
  runtime::Writer<msg::Progress>* progress = nullptr;
};

/// The plant's state publisher (see above); one thread (the loop's) uses it.
class StatePublisher {
 public:
  /// `process`: the stop request. Both must outlive it.
  StatePublisher(const LoopSettings& settings, runtime::ProcessContext* process,
                 const StateWriters& writers);

  /// A required monitor: the run fails once fewer than `readers` readers of the state topic
  /// (those matched at the start) are left, checked with the progress (a reader's match ends
  /// when its participant's lease does: its process or host is gone). Without it (0), a reader
  /// that leaves is an event and one that joins later counts from then on.
  void RequireStateReaders(int readers) { required_state_readers_ = readers; }
  /// Asked before a write of the state held up by back-pressure (lockstep) is tried again: true,
  /// with the message, gives it up (the plant: an input peer vanished, found by its liveliness
  /// sooner than a dead reader by its participant's lease). Without it, the write is tried
  /// again while the readers are there.
  void GiveUpWhen(std::function<bool(std::uint64_t step, std::string* error)> give_up) {
    give_up_ = std::move(give_up);
  }
  /// Where the events the publisher notices go (PlantAccount::Event): an optional monitor that
  /// left.
  void TellEvents(std::function<void(std::uint64_t step, const LoopEvent&)> events) {
    events_ = std::move(events);
  }

  /// The state `x` of `step`, with the outputs of `inputs` (the samples of that step), and at
  /// every progress interval (but the last step's) the readers' check and the progress.
  PublishStatus Publish(std::uint64_t step, const plant::StateVector& x,
                        const plant::InputSample& inputs, std::string* error);
  /// The state of the last step, after the loop, and the progress to it.
  PublishStatus PublishFinal(std::uint64_t step, const plant::StateVector& x,
                             const plant::InputSample& inputs, std::string* error);
  /// kReaderVanished, with its message, when fewer than `required` readers of the state topic
  /// are matched at `step`; kOk otherwise (always for 0).
  PublishStatus StateReadersThere(std::uint64_t step, int required, std::string* error) const;

 private:
  void NoteStateReaders(std::uint64_t step);
  void PublishProgress(std::uint64_t step);

  const LoopSettings settings_;
  runtime::ProcessContext* process_;
  StateWriters writers_;
  const std::uint64_t final_step_;  // N: the state of the last step
  // Real time: the open-loop producers' window moves on every 8 steps, so that they publish a
  // few samples at a time: a burst of 64 road samples every 64 ms (the lockstep setting) makes
  // the closed-loop driver's answer late at every burst.
  const std::uint64_t progress_every_;
  int required_state_readers_ = 0;
  int state_readers_seen_ = 0;  // NoteStateReaders
  std::function<bool(std::uint64_t, std::string*)> give_up_;
  std::function<void(std::uint64_t, const LoopEvent&)> events_;
};

}  // namespace roadrig::plant_node
