#pragma once
// The plant's side of the control topic (runtime/control.h): which of the processes heard ready
// it takes into the run at its start (one road, the first; every driver and monitor; none of
// another launch), which it lets join a run under way, whose samples are of the run, and the
// other plants on its run id, of which the one that holds the run id keeps it.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "idl/roadrig.h"

namespace roadrig::node {

class Control;
struct ControlSender;

/// The plant's admission, made by its Control (Control::admission) and kept for its life.
class PlantAdmission {
 public:
  /// `channel` outlives it.
  explicit PlantAdmission(Control* channel) : c_(channel) {}

  /// Before its start: admits the processes heard ready (one road, the first; every driver and
  /// monitor; none of another launch) and returns how many.
  std::size_t Admit();
  /// The instances admitted (Admit), which the plant's start and end carry.
  const std::vector<std::uint64_t>& admitted() const { return admitted_; }
  /// During the run: whether samples of `role` from `participant`
  /// (runtime::SampleInfo::participant) come from a process it took into the run (the road
  /// admitted at the barrier, or in real time one that joined later; a driver or monitor heard
  /// ready). Reads the control messages that arrived first, so that a process that joined a
  /// moment ago is known.
  bool Admitted(std::uint64_t participant, msg::Role role);
  /// What the process of `participant` said it is in its ready, as an InputSource of role
  /// `role`; false (only the role set) when no message of it was heard.
  bool Identify(std::uint64_t participant, msg::Role role, msg::InputSource* out) const;
  /// Before it admits: until a control message of every other plant of this run id that
  /// discovery found has arrived (at most `timeout`), so that a plant that holds the run id is
  /// heard, and this one refuses itself (false with error, Control::refused).
  bool HearOtherPlants(std::chrono::milliseconds timeout, std::string* error);
  /// Before it admits: until every driver of this run id that discovery found has said ready (at
  /// most `timeout`), so that two drivers started together are both admitted and the stronger
  /// steers from step 0: one that turns ready only as the run starts has its writer made already
  /// and cannot follow. False with `error` as Control::Pump.
  bool HearDiscoveredDrivers(std::chrono::milliseconds timeout, std::string* error);

  // For Control::Pump.
  /// A joiner's message once this plant started: whether it is of the run (admitted, or one
  /// that joins under way: a driver, a monitor, in real time a road, of this scenario and clock).
  bool TakesPart(const msg::RunControl& m, std::uint64_t sender);
  /// A joiner heard ready for the first time.
  void NoteReady(std::uint64_t sender) { ready_order_.push_back(sender); }
  /// Whether `sender` counts among the run's processes (every one heard before the start).
  bool OfThisRun(std::uint64_t sender) const;
  /// A message of another plant on this run id, `s` what it said so far: false (with `error`,
  /// Control::refused) when that plant holds the run id and this one gives way.
  bool FromOtherPlant(const msg::RunControl& m, std::uint64_t from, std::uint64_t participant,
                      const ControlSender& s, std::string* error);

 private:
  Control* c_;
  std::vector<std::uint64_t> ready_order_;  // the joiners heard ready, in the order heard
  std::vector<std::uint64_t> admitted_;     // Admit's
  std::vector<std::uint64_t> late_;         // joined the run under way
};

}  // namespace roadrig::node
