#pragma once
// The plant's admission of its inputs: takes the road and driver samples off their topics,
// checks each (from a writer the run admitted, of this run, values in range) and offers it to
// its topic's gate (input_gate.h: refused, late, held and conflicting samples counted, the
// ownership switch of the driver), watches the two producers for a vanished peer, and resolves
// a step's samples by the input policy. In lockstep it blocks until a step's samples are there
// (or refused), and a vanished producer ends the run; in real time it takes what is there at the
// deadline, and a vanished producer is an event while the policy holds its steps.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "idl/roadrig.h"
#include "plant/integrator/input_source.h"
#include "plant/node/input_gate.h"
#include "plant/node/plant_loop.h"
#include "runtime/bus.h"
#include "runtime/node_common.h"
#include "runtime/status.h"

namespace roadrig::plant_node {

/// What became of the inputs of a step (InputAdmission). kPeerVanished and kPolicyStop end the
/// run; their message is made once, when it happens.
enum class InputStatus {
  kReady,         ///< the samples are there or refused (TakeFor), or resolved (Resolve)
  kTook,          ///< lockstep: a sample of the step taken, another still awaited (TakeFor)
  kWaiting,       ///< lockstep: nothing came within the period (TakeFor)
  kPeerVanished,  ///< lockstep: the road or the driver process vanished
  kPolicyStop,    ///< the input policy ends the run (on_missing: stop, or too many held)
};

/// The readers of the plant's inputs (they must outlive the InputAdmission).
struct InputReaders {
  runtime::Reader<msg::RoadSample>* road = nullptr;
  runtime::Reader<msg::DriverCommand>* driver = nullptr;
};

/// The plant's input admission (see above); one thread (the loop's) uses it.
class InputAdmission {
 public:
  /// `clock`: the loop's; `status`: counts the late samples; `log`: the
  /// loop's lines (a refused sample's, at a limited rate). All must outlive it. Allocates its
  /// gates' windows (4096 steps each).
  InputAdmission(const LoopSettings& settings, runtime::Clock* clock, const InputReaders& readers,
                 node::StatusReporter* status, LoopLog* log);

  /// Whether a sample of `role` from `participant` comes from a process of the run
  /// (node::Control::Admitted); without it, every writer's samples are taken.
  void AdmitOnly(std::function<bool(std::uint64_t participant, msg::Role role)> admitted) {
    admitted_ = std::move(admitted);
  }

  /// Real time: every sample there, without blocking, checked and offered while `step` is due.
  /// At most 1024 of each topic, so that a peer flooding a topic cannot stretch one step's work
  /// without bound (what is left waits for the next step).
  void Drain(std::uint64_t step);
  /// Lockstep: kReady once the road and driver samples of `step` are there or refused; else,
  /// unless a peer vanished (kPeerVanished with `error`: CheckPeers, before every take), blocks up
  /// to `period` for the one missing: kTook with a sample, kWaiting without. The waiting between
  /// (the stop, the timeout) is runtime::RunRole's.
  InputStatus TakeFor(std::uint64_t step, std::chrono::nanoseconds period, std::string* error);
  /// What TakeFor still waits for: "road sample for step 12" (the road's first).
  std::string Awaited(std::uint64_t step) const;

  /// Real time: whether the road (WatchRoad) or the driver (WatchDriver) vanished or came back
  /// since the last call: the event of it, or none.
  std::optional<LoopEvent> WatchRoad();
  std::optional<LoopEvent> WatchDriver();
  /// Lockstep: kPeerVanished, naming it, once the road or the driver vanished at `step`
  /// (node::VanishWatch); kReady otherwise, and always in real time (WatchRoad, WatchDriver).
  InputStatus CheckPeers(std::uint64_t step, std::string* error);

  /// The samples of `step` by the input policy (sample(), resolution()); kPolicyStop with the
  /// policy's message when it ends the run. Counts the steps found late on the status topic.
  InputStatus Resolve(std::uint64_t step, std::string* error);

  /// The inputs of the step last resolved (a default sample before any).
  const plant::InputSample& sample() const { return sample_; }
  /// How the inputs of the step last resolved came to be.
  InputResolution resolution() const;

  /// The counts of the road's and the driver's gates: refused by kind, late, held, conflicts.
  const GateCounts& road_counts() const { return roads_.counts(); }
  const GateCounts& driver_counts() const { return drivers_.counts(); }

 private:
  template <class Sample>
  void Admit(const Sample& s, const runtime::SampleInfo& info, msg::Role role,
             InputGate<Sample>* gate, std::array<RateLimit, kBadKinds>* limits,
             node::VanishWatch* watch, const char* topic);
  std::optional<LoopEvent> Watch(int alive, int matched, node::VanishWatch* watch, bool* gone,
                                 const LoopEvent& vanished, const LoopEvent& back);

  const LoopSettings settings_;
  runtime::Clock* clock_;
  InputReaders readers_;
  node::StatusReporter* status_;
  LoopLog* log_;
  std::function<bool(std::uint64_t, msg::Role)> admitted_;
  std::uint64_t due_ = 0;  // the step Drain or TakeFor takes samples for
  InputGate<msg::RoadSample> roads_;
  InputGate<msg::DriverCommand> drivers_;
  std::array<RateLimit, kBadKinds> road_limits_;  // per kind of refusal
  std::array<RateLimit, kBadKinds> driver_limits_;
  RateLimit late_limit_;
  RateLimit conflict_limit_;
  node::VanishWatch road_watch_;
  node::VanishWatch driver_watch_;
  bool road_gone_ = false;
  bool driver_gone_ = false;
  plant::InputSample sample_;
  std::uint32_t driver_strength_ = 0;  // of the driver command last resolved
};

}  // namespace roadrig::plant_node
