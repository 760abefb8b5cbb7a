#pragma once
// A joiner's side of the control topic (runtime/control.h): the one plant whose run this process
// is of (bound from its first message of this launch that admits it), the samples of that plant
// only, whether it may join a run that started without it, and a plant discovered that never
// speaks (a stalled DDS Security handshake: join again with a new participant).

#include <cstdint>
#include <optional>
#include <string>

#include "idl/roadrig.h"
#include "runtime/clock.h"

namespace roadrig::node {

class Control;
struct ControlSender;
struct NodeOptions;

/// The binding of a road, driver or monitor, made by its Control (Control::binding).
class JoinerBinding {
 public:
  /// `channel` outlives it.
  explicit JoinerBinding(Control* channel) : c_(channel) {}

  /// Whether this process may join a run that started without it (a producer with --rejoin, a
  /// driver: a person may take over at any time, by ownership; a monitor of a run whose monitor
  /// is optional), and whether it may join again with a new participant.
  void Apply(const NodeOptions& options);

  /// Whether a sample of a writer of `participant` (runtime::SampleInfo::participant) may be
  /// its plant's (the participant of the plant it is bound to; before it is bound, any not known
  /// to be another run's). For Reader::AcceptOnly of the plant's topics.
  bool FromOurPlant(std::uint64_t participant) const;
  /// The last error was kUnheardPlantRejoin's: this process may join again
  /// (runtime::Role::Rejoin).
  bool rejoin() const { return rejoin_; }

  // For Control.
  /// Before its start, with DDS Security and a rejoin allowed: true (rejoin(), with `error`)
  /// once its plant has been discovered kUnheardPlantRejoin ago and no plant was heard.
  bool PlantUnheard(std::string* error);
  /// A plant's message, `s` what that plant said so far: binds this process to the plant of its
  /// run, takes its commands; false (with `error`) when it ends this process's part (a refusal:
  /// Control::refused; an abort; another scenario).
  bool FromPlant(const msg::RunControl& m, std::uint64_t from, std::uint64_t participant,
                 ControlSender* s, std::string* error);
  /// Another joiner's message: whether its sender is of this run (once the plant started, among
  /// those it admitted; a driver may join late: ownership decides among drivers).
  bool OfItsRun(std::uint64_t sender, msg::Role from, std::uint64_t participant);
  /// Whether `sender` counts among the run's processes (its plant's admitted, once known).
  bool OfThisRun(std::uint64_t sender) const;

 private:
  Control* c_;
  bool late_ok_ = false;
  bool may_rejoin_ = false;
  bool rejoin_ = false;
  std::optional<runtime::TimePoint> plant_discovered_at_;  // PlantUnheard
  std::uint64_t bound_ = 0;                                // the plant instance of its run
  std::uint64_t plant_participant_ = 0;                    // its plant's participant
};

}  // namespace roadrig::node
