#pragma once
// What the four processes share beyond the transport: their command-line options, the stop flag
// of SIGINT/SIGTERM, the protocol's timing constants, a peer's vanishing, and the words of the
// start-up barrier's diagnosis. The run-control channel is runtime/control.h.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "runtime/bus.h"
#include "runtime/process_context.h"
#include "runtime/security.h"

namespace roadrig::node {

/// Options every process takes (flags of `roadrig road|driver|plant|monitor`).
struct NodeOptions {
  int domain_id = 0;
  std::string run_id = "run";
  std::string topic_prefix = "roadrig";
  std::string qos_file;             ///< default: deploy/qos/local.xml of the source tree
  double barrier_timeout_s = 30.0;  ///< how long to wait for the peers at start
  double peer_timeout_s = 5.0;      ///< how long a step may wait for a live peer's sample
  /// From the scenario: whether the run waits for a monitor at the start (so that the producers
  /// wait for its readers too) or lets one join late.
  bool monitor_required = true;
  /// `--clock realtime`: the plant paces itself on the wall clock; every process offers a
  /// shorter liveliness lease (kRealtimeLease) and its writers never block on a reader.
  bool realtime = false;
  /// `--normal-scheduler`: in real time, the plant and a closed-loop driver keep the normal
  /// scheduler and pageable memory instead of SCHED_FIFO and locked memory
  /// (runtime/scheduling.h).
  bool normal_scheduler = false;
  /// `--rejoin`: a producer restarted while its run goes on takes up at the plant's progress
  /// (plus the producers' window) instead of step 0; the steps it missed were held by the plant.
  bool rejoin = false;
  /// `--peers`: unicast discovery to these IPv4 addresses (transport::BusOptions::peers).
  std::vector<std::string> peers;
  /// `--discovery-server`: Fast DDS discovery servers (transport::BusOptions).
  std::vector<std::string> discovery_servers;
  /// `--session`, given by `roadrig launch` to its processes (0: none): node::Control::Apply.
  std::uint64_t session = 0;
  /// `--security DIR [--identity NAME]`, checked (security::Check): DDS Security; empty: none.
  security::Identity security{};
  /// Not a flag: set by runtime::RunRejoiningRole while this process may still join again
  /// with a new participant (Control's kUnheardPlantRejoin).
  bool may_rejoin = false;
};

/// A joiner of a secured run that has discovered its plant (and no other plant heard) but has
/// not heard one message of it this long before its start asks to join again with a new
/// participant (Control::rejoin, runtime::RunRejoiningRole). Fast DDS 2.9's authentication
/// handshake between two participants sometimes stalls for good, logging nothing; a new
/// participant has a handshake of its own. A healthy plant's ready arrives within a second or
/// two of its discovery, also on a loaded machine.
inline constexpr std::chrono::seconds kUnheardPlantRejoin{8};

/// The version of the run-control protocol (docs/protocol.md): 2 since RunControl told who sent
/// it (instance, session, admitted, host, pid, since_ns); 3 since it says what the sender is
/// (name, vendor, version, inputs_source) and the plant's report whose samples it integrated.
inline constexpr int kProtocolVersion = 3;

/// Installs handlers that set the stop flag on SIGINT and SIGTERM.
void InstallStopHandlers();
/// True once SIGINT or SIGTERM arrived (a process reports it:
/// runtime::ProcessContext::stop_requested).
bool StopRequested();
/// Sets the stop flag as the signals do (runtime/known_faults.h: Fast DDS can no longer serve).
void RequestStop();

/// Lockstep: how long a peer's writers, still matched, must stay not alive with no sample of it
/// before it counts as vanished. In lockstep a lapse alone is only a suspicion: a process starved
/// of CPU can miss its writers' 200 ms lease while it is alive (a false alarm under load throws
/// a recording away). The confirmation is the participant's lease (kParticipantLease): a peer whose
/// writers left (its lease ended, or it quit) has vanished at once. A peer of another DDS
/// implementation whose participant lease is long is found by its lapse after this.
inline constexpr std::chrono::milliseconds kLockstepLapse{2000};

/// The participant lease of every roadrig process (deploy/qos; runtime::SimWorld): a process or
/// host that is gone leaves its peers after this, announced every kParticipantLease / 4.
inline constexpr std::chrono::milliseconds kParticipantLease{600};

/// Real-time mode: the lease offered by every process's manual-by-topic writers, and the grace
/// after it. A dead peer is noticed within 100 + 50 ms (plus the reader's own check), inside the
/// 250 ms a HIL rig asks for; the plant does not wait for it meanwhile (its input policy holds).
inline constexpr std::chrono::milliseconds kRealtimeLease{100};
inline constexpr std::chrono::milliseconds kRealtimeVanishGrace{50};

/// Watches one peer: whether it vanished, after it was there.
/// - Real time: its writers not alive (lapsed or left) and no sample of it for the grace (50 ms):
///   fast, as a deadline asks.
/// - Lockstep: its writers left (matched before, none now: its participant's lease ended or it
///   quit), at once; or not alive and not heard from for kLockstepLapse. A sample proves life
///   whatever the liveliness says: a busy reader's liveliness updates can lag its data.
class VanishWatch {
 public:
  /// `lapse_grace`: how long a lapse with no sample takes to count; `left_is_final`: writers
  /// that left count at once (lockstep).
  VanishWatch(const runtime::Clock* clock, std::chrono::milliseconds lapse_grace,
              bool left_is_final)
      : clock_(clock), grace_(lapse_grace), left_is_final_(left_is_final) {}
  /// The rule of `realtime` or lockstep, with the project's figures.
  static VanishWatch For(const runtime::Clock* clock, bool realtime) {
    return realtime ? VanishWatch(clock, kRealtimeVanishGrace, false)
                    : VanishWatch(clock, kLockstepLapse, true);
  }
  /// A sample of the peer arrived: a lapse counts from now on.
  void Heard() {
    seen_ = true;
    if (lost_) lost_at_ = clock_->Now();
  }
  /// `alive_writers`, `matched_writers`: the peer's writers alive and matched now
  /// (Reader::alive_writers, Reader::matched).
  bool Vanished(int alive_writers, int matched_writers) {
    const auto now = clock_->Now();
    if (matched_writers > 0) matched_seen_ = true;
    if (left_is_final_ && matched_seen_ && matched_writers == 0) {
      why_ = "its writer left: its participant's lease ended or it quit";
      return true;
    }
    if (alive_writers > 0) {
      seen_ = true;
      lost_ = false;
      return false;
    }
    if (!seen_) return false;
    if (!lost_) {
      lost_ = true;
      lost_at_ = now;
    }
    if (now - lost_at_ < grace_) return false;
    why_ = matched_writers == 0 ? "its writer left"
                                : "its writer lost liveliness, and no sample of it came";
    return true;
  }
  /// Why Vanished said so, for the message.
  const char* why() const { return why_; }

 private:
  const runtime::Clock* clock_;
  std::chrono::milliseconds grace_;
  bool left_is_final_;
  bool seen_ = false;
  bool matched_seen_ = false;
  bool lost_ = false;
  const char* why_ = "";
  std::chrono::steady_clock::time_point lost_at_;
};

/// Why a peer's control message cannot be read, naming the field that holds no value of its
/// enum ("RunControl.command 9 is not a command"); empty when the message can be read. A peer
/// may send any number: an IDL enum field takes whatever 32 bits arrived.
std::string InvalidControl(const msg::RunControl& m);

/// The clock a control message says its sender runs on (a field left out, kClockUnset, is
/// lockstep). For a message that InvalidControl accepted.
inline msg::Clock ClockOf(const msg::RunControl& m) {
  return m.clock() == msg::kClockRealtime ? msg::kClockRealtime : msg::kClockLockstep;
}
/// "realtime" or "lockstep", as --clock names them.
inline const char* ClockName(msg::Clock clock) {
  return clock == msg::kClockRealtime ? "realtime" : "lockstep";
}

/// What a process waiting at the start-up barrier heard, for its timeout's message: the
/// roadrig processes discovered on its domain (role, run, address), and for each role of
/// `missing` its likely cause (another --run-id, topics that do not match, not discovered at
/// all); with nothing discovered, what to check. `seen`: ProcessContext::Participants(); `secured`:
/// the run has DDS Security (ProcessContext::secured: a peer discovered but unheard may be a
/// stalled handshake).
std::string DescribeHeard(const std::vector<runtime::Participant>& seen, const std::string& run_id,
                          const std::vector<msg::Role>& missing, bool secured = false);

}  // namespace roadrig::node
