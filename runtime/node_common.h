#pragma once
// What the four processes share beyond the transport: their command-line options, the stop flag
// of SIGINT/SIGTERM, and the run-control channel (ready, start, end, abort) with the
// start-up barrier's checks.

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

/// How a wait on the control topic ended (Control::WaitFor); all but kDone with the error text.
enum class WaitOutcome {
  kDone,      ///< every role awaited announced the command
  kTimedOut,  ///< the timeout passed first
  kStopped,   ///< the process was asked to stop
  kEnded,     ///< a peer ended this process's part: an abort, another parameter hash, a refusal
};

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

/// What a process says of itself on the control topic (Control::Create).
struct RunMember {
  msg::Role role = msg::kRoleNone;
  std::string parameter_hash;  ///< of the resolved scenario
  std::uint64_t exchange_steps = 0;
  std::int64_t exchange_step_ns = 0;
  std::uint32_t reads = 0;  ///< the msg::kReads* bits of the topics this process reads
  bool realtime = false;    ///< it runs with --clock realtime
};

/// One process's view of the control topic.
class Control {
 public:
  /// Throws runtime::Error. `process` outlives it.
  static std::unique_ptr<Control> Create(runtime::Bus* bus, runtime::ProcessContext* process,
                                         const RunMember& member);
  /// Publishes `command` for this process (the plant's start and end carry the instances it
  /// admitted: Admit).
  bool Announce(msg::Command command);
  /// The run-id rules of `options`: its launch's session (NodeOptions::session: a joiner of a
  /// launch belongs to its launch's plant only, and that plant admits no joiner of another
  /// launch), and whether this process may join a run that started without it (a producer with
  /// --rejoin, a driver: a person may take over at any time, by ownership; a monitor of a run
  /// whose monitor is optional).
  void Apply(const NodeOptions& options) {
    session_ = options.session;
    domain_ = options.domain_id;
    late_ok_ = options.rejoin || role_ == msg::kRoleDriver ||
               (role_ == msg::kRoleMonitor && !options.monitor_required);
    may_rejoin_ = options.may_rejoin;
  }
  /// The last error was kUnheardPlantRejoin's: this process may join again
  /// (runtime::Role::Rejoin).
  bool rejoin() const { return rejoin_; }
  /// What this process says it is in its messages (RunControl name, vendor, version,
  /// inputs_source): by default "roadrig ROLE", "roadrig", this build's version, and for a road
  /// or driver its scenario's own inputs (msg::kSourceScenario).
  void SetIdentity(const std::string& name, msg::SourceKind inputs_source) {
    name_ = name;
    inputs_source_ = inputs_source;
  }
  /// The plant: what the process of `participant` (runtime::SampleInfo::participant) said it is
  /// in its ready, as an InputSource of role `role`; false (only the role set) when no message
  /// of it was heard.
  bool Identify(std::uint64_t participant, msg::Role role, msg::InputSource* out) const;
  /// The plant, before its start: admits the processes heard ready (one road, the first; every
  /// driver and monitor; none of another launch) and returns how many.
  std::size_t Admit();
  /// The plant, during the run: whether samples of `role` from `participant`
  /// (runtime::SampleInfo::participant) come from a process it took into the run (the road
  /// admitted at the barrier, or in real time one that joined later; a driver or monitor heard
  /// ready). Reads the control messages that arrived first, so that a process that joined a
  /// moment ago is known.
  bool Admitted(std::uint64_t participant, msg::Role role);
  /// The plant, before it admits: until a control message of every other plant of this run id
  /// that discovery found has arrived (at most `timeout`), so that a plant that holds the run id
  /// is heard, and this one refuses itself (false with error, refused()).
  bool HearOtherPlants(std::chrono::milliseconds timeout, std::string* error);
  /// The plant, before it admits: until every driver of this run id that discovery found has
  /// said ready (at most `timeout`), so that two drivers started together are both admitted and
  /// the stronger steers from step 0: one that turns ready only as the run starts has its writer
  /// made already and cannot follow. False with `error` as Pump.
  bool HearDiscoveredDrivers(std::chrono::milliseconds timeout, std::string* error);
  /// The last error was a refusal of this process's run id (another run holds it, or the run
  /// started without this process): exit 2, bad usage, not a failure of the run.
  bool refused() const { return refused_; }
  /// Reads control messages for up to `timeout`; false (with error) when a peer announced a run
  /// with another parameter hash, or aborted. A message InvalidControl refuses is logged (once
  /// per participant) and ignored.
  bool Pump(std::chrono::milliseconds timeout, std::string* error);
  /// The last command heard from `role` (kCommandNone when none).
  msg::Command Last(msg::Role role) const;
  /// This process announced its start (the plant) or heard its plant's (a joiner).
  bool started() const;
  /// A joiner, once started(): its plant's start took this process into the run (it was heard
  /// ready at the barrier); false for one that joined a run under way (its barrier waits for
  /// one ready driver, not for every one).
  bool AdmittedAtStart() const;
  /// A joiner: whether a sample of a writer of `participant` (runtime::SampleInfo::participant)
  /// may be its plant's (the participant of the plant it is bound to; before it is bound, any
  /// not known to be another run's). For Reader::AcceptOnly of the plant's topics.
  bool FromOurPlant(std::uint64_t participant) const;
  /// Whether `participant` is known to be a process of another run on this run id (another
  /// plant, a process of another launch, one this run's plant did not admit).
  bool OfAnotherRun(std::uint64_t participant) const { return others_.count(participant) != 0; }
  /// `hold` runs between the control messages while this process waits at the barrier, until
  /// its start (Reader::Hold of its readers: another run's writers on this run id must not wait
  /// for them). The readers must live until the start.
  void WhileWaiting(std::function<void()> hold) { holds_.push_back(std::move(hold)); }
  /// A reader of this process that must have matched a writer, on its own side, before the
  /// process announces ready (a joiner) or starts the run (the plant): a volatile reader drops
  /// what a writer sent before the reader had matched it, and with DDS Security the reader's
  /// side can match well after the writer's (its keys come in a handshake of their own).
  /// `matched`: the reader's matched writers (or a producer's writer's matched readers: its
  /// plant's reader); `what` for the timeout's message ("a writer of the state topic").
  void NeedsWriter(std::function<int()> matched, std::string what, int at_least = 1) {
    needs_.push_back({std::move(matched), std::move(what), at_least});
  }
  /// Until every NeedsWriter reader matched a writer (at most `timeout`); false with `error`
  /// naming the topics still without one.
  bool AwaitWriters(std::chrono::milliseconds timeout, std::string* error);
  /// Waits until every role in `roles` announced `command` (or a later one): kDone, or what
  /// ended the wait with `error` (on a timeout it names the processes that are missing).
  WaitOutcome WaitFor(std::initializer_list<msg::Role> roles, msg::Command command,
                      std::chrono::milliseconds timeout, std::string* error);
  /// How many processes heard so far read any of the topics in `mask` (each process counted
  /// once, however many share its role; one killed before the start still counts).
  int Readers(std::uint32_t mask) const;
  /// Those of them of role `role`.
  int Readers(std::uint32_t mask, msg::Role role) const;
  /// The participants (runtime::SampleInfo::participant) of the processes Readers(mask) counts:
  /// whose readers a writer of those topics awaits (Writer::WaitForReadersOf), so that a reader
  /// of someone else (another program's, a process of another run) does not stand in for one.
  std::vector<std::uint64_t> ReaderParticipants(std::uint32_t mask) const;

 private:
  Control() = default;
  msg::Role role_ = msg::kRoleNone;
  std::string hash_;
  std::uint64_t steps_ = 0;
  std::int64_t step_ns_ = 0;
  std::string run_id_;
  runtime::ProcessContext* process_ = nullptr;
  std::unique_ptr<runtime::Writer<msg::RunControl>> writer_;
  std::unique_ptr<runtime::Reader<msg::RunControl>> reader_;
  std::map<msg::Role, msg::Command> last_;
  std::map<std::uint64_t, std::uint32_t> reads_of_;  // by the sender's control writer
  std::map<std::uint64_t, msg::Role> role_of_;       // likewise
  std::uint32_t reads_ = 0;
  msg::Clock clock_ = msg::kClockLockstep;  // RunControl::clock of this process
  std::string mismatch_;                    // a plant of another scenario, heard by a peer
  // One run per run id (docs/protocol.md): who this process is, and the plants it heard.
  struct Sender {
    msg::Role role = msg::kRoleNone;
    msg::Command command = msg::kCommandNone;
    std::uint64_t session = 0;
    std::string host;
    std::uint32_t pid = 0;
    std::int64_t since_ns = 0;
    std::vector<std::uint64_t> admitted;
    std::uint64_t participant = 0;  // runtime::SampleInfo::participant of its messages
    std::array<char, 32> name{}, vendor{}, version{};  // what it said it is (protocol 3)
    msg::SourceKind inputs_source = msg::kSourceUnsaid;
  };
  bool Refuse(const std::string& why, std::string* error);
  // A joiner of a secured run that may join again, before its start: true (rejoin(), with
  // `error`) once its plant has been discovered kUnheardPlantRejoin ago and no plant was heard.
  bool PlantUnheard(std::string* error);
  // The live participants of `role` and this run id that discovery found (this process's
  // excluded).
  int Discovered(msg::Role role) const;
  // Pumps the control topic (holding the readers) until `done` or `timeout`; false (with
  // `error`) as Pump.
  bool PumpUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                 std::string* error);
  int PlantsDiscovered() const { return Discovered(msg::kRolePlant); }
  // A sender counted among this run's processes (its plant's admitted, once known).
  bool OfThisRun(std::uint64_t sender) const;
  std::string InUse(const Sender& plant) const;
  // A plant message of instance `from`: false with `error` when it ends this process's part.
  bool FromPlant(const msg::RunControl& m, std::uint64_t from, std::uint64_t participant,
                 std::string* error);
  // Whether `m`, of a writer of `participant`, can be read (InvalidControl); the first refused
  // message of a participant is logged.
  bool Readable(const msg::RunControl& m, std::uint64_t participant);
  std::uint64_t instance_ = 0;
  std::string name_;  // SetIdentity
  msg::SourceKind inputs_source_ = msg::kSourceUnsaid;
  std::uint64_t session_ = 0;
  int domain_ = 0;
  std::string host_;
  std::uint32_t pid_ = 0;
  std::int64_t since_ns_ = 0;
  bool late_ok_ = false;
  bool refused_ = false;
  bool may_rejoin_ = false;
  bool rejoin_ = false;
  std::optional<runtime::TimePoint> plant_discovered_at_;  // PlantUnheard
  std::uint64_t bound_ = 0;                   // a joiner: the plant instance of its run
  std::map<std::uint64_t, Sender> plants_;    // every other plant instance heard
  std::map<std::uint64_t, Sender> joiners_;   // the plant: every process heard ready
  std::vector<std::uint64_t> ready_order_;    // the plant: in the order heard
  std::vector<std::uint64_t> admitted_;       // the plant's, from Admit
  std::vector<std::uint64_t> late_;           // the plant's: joined the run under way
  std::uint64_t plant_participant_ = 0;       // a joiner: its plant's participant
  std::set<std::uint64_t> others_;            // participants of another run
  std::vector<std::function<void()>> holds_;  // WhileWaiting
  struct Need {
    std::function<int()> matched;
    std::string topic;
    int at_least = 1;
  };
  std::vector<Need> needs_;             // NeedsWriter
  std::set<std::uint64_t> unreadable_;  // participants whose control messages were refused
};

}  // namespace roadrig::node
