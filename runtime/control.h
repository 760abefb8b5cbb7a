#pragma once
// The run-control channel of a process (ready, start, end, abort; docs/protocol.md): its writer
// and reader of the control topic, what this process says of itself, what it heard of every
// other process, and the waits of the start-up barrier. What only the plant does with what it
// hears is its admission (runtime/plant_admission.h); what only a joiner (road, driver,
// monitor) does, its binding to the plant of its run (runtime/joiner_binding.h).

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "idl/roadrig.h"
#include "runtime/bus.h"
#include "runtime/joiner_binding.h"
#include "runtime/node_common.h"
#include "runtime/plant_admission.h"
#include "runtime/process_context.h"

namespace roadrig::node {

/// How a wait on the control topic ended (Control::WaitFor); all but kDone with the error text.
enum class WaitOutcome {
  kDone,      ///< every role awaited announced the command
  kTimedOut,  ///< the timeout passed first
  kStopped,   ///< the process was asked to stop
  kEnded,     ///< a peer ended this process's part: an abort, another parameter hash, a refusal
};

/// What a process says of itself on the control topic (Control::Create).
struct RunMember {
  msg::Role role = msg::kRoleNone;
  std::string parameter_hash;  ///< of the resolved scenario
  std::uint64_t exchange_steps = 0;
  std::int64_t exchange_step_ns = 0;
  std::uint32_t reads = 0;  ///< the msg::kReads* bits of the topics this process reads
  bool realtime = false;    ///< it runs with --clock realtime
};

/// Another process as its control messages described it (one run per run id, docs/protocol.md).
struct ControlSender {
  msg::Role role = msg::kRoleNone;
  msg::Command command = msg::kCommandNone;  ///< the latest heard
  std::uint64_t session = 0;
  std::string host;
  std::uint32_t pid = 0;
  std::int64_t since_ns = 0;
  std::vector<std::uint64_t> admitted;  ///< a plant's: the instances its start admitted
  std::uint64_t participant = 0;        ///< runtime::SampleInfo::participant of its messages
  std::array<char, 32> name{}, vendor{}, version{};  ///< what it said it is (protocol 3)
  msg::SourceKind inputs_source = msg::kSourceUnsaid;
};

/// One process's view of the control topic.
class Control {
 public:
  /// Throws runtime::Error. `process` outlives it.
  static std::unique_ptr<Control> Create(runtime::Bus* bus, runtime::ProcessContext* process,
                                         const RunMember& member);
  ~Control();
  /// Publishes `command` for this process (the plant's start and end carry the instances it
  /// admitted: PlantAdmission::Admit).
  bool Announce(msg::Command command);
  /// The run-id rules of `options`: its launch's session (NodeOptions::session: a joiner of a
  /// launch belongs to its launch's plant only, and that plant admits no joiner of another
  /// launch), and a joiner's (JoinerBinding::Apply).
  void Apply(const NodeOptions& options);
  /// The plant's admission; only the plant has one (a defect otherwise: std::logic_error).
  PlantAdmission& admission();
  /// A joiner's binding; only a road, driver or monitor has one (std::logic_error otherwise).
  JoinerBinding& binding();
  const JoinerBinding& binding() const;
  /// A joiner whose last error was kUnheardPlantRejoin's: it may join again
  /// (runtime::Role::Rejoin). Never the plant.
  bool rejoin() const { return binding_ != nullptr && binding_->rejoin(); }
  /// What this process says it is in its messages (RunControl name, vendor, version,
  /// inputs_source): by default "roadrig ROLE", "roadrig", this build's version, and for a road
  /// or driver its scenario's own inputs (msg::kSourceScenario).
  void SetIdentity(const std::string& name, msg::SourceKind inputs_source) {
    name_ = name;
    inputs_source_ = inputs_source;
  }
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
  // The two sides read what the channel heard and is, and refuse through it.
  friend class PlantAdmission;
  friend class JoinerBinding;

  Control() = default;
  bool Refuse(const std::string& why, std::string* error);
  // The live participants of `role` and this run id that discovery found (this process's
  // excluded).
  int Discovered(msg::Role role) const;
  int PlantsDiscovered() const { return Discovered(msg::kRolePlant); }
  // Pumps the control topic (holding the readers) until `done` or `timeout`; false (with
  // `error`) as Pump.
  bool PumpUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                 std::string* error);
  // A sender counted among this run's processes (the plant's admitted; a joiner's plant's).
  bool OfThisRun(std::uint64_t sender) const;
  std::string InUse(const ControlSender& plant) const;
  // A plant message of instance `from`: false with `error` when it ends this process's part.
  bool FromPlant(const msg::RunControl& m, std::uint64_t from, std::uint64_t participant,
                 std::string* error);
  // Whether `m`, of a writer of `participant`, can be read (InvalidControl); the first refused
  // message of a participant is logged.
  bool Readable(const msg::RunControl& m, std::uint64_t participant);

  // Who this process is.
  msg::Role role_ = msg::kRoleNone;
  std::string hash_;
  std::uint64_t steps_ = 0;
  std::int64_t step_ns_ = 0;
  std::string run_id_;
  std::uint32_t reads_ = 0;
  msg::Clock clock_ = msg::kClockLockstep;  // RunControl::clock of this process
  std::uint64_t instance_ = 0;
  std::string name_;  // SetIdentity
  msg::SourceKind inputs_source_ = msg::kSourceUnsaid;
  std::uint64_t session_ = 0;
  int domain_ = 0;
  std::string host_;
  std::uint32_t pid_ = 0;
  std::int64_t since_ns_ = 0;
  // Its endpoints and process.
  runtime::ProcessContext* process_ = nullptr;
  std::unique_ptr<runtime::Writer<msg::RunControl>> writer_;
  std::unique_ptr<runtime::Reader<msg::RunControl>> reader_;
  // What it heard.
  std::map<msg::Role, msg::Command> last_;
  std::map<std::uint64_t, std::uint32_t> reads_of_;  // by the sender's control writer
  std::map<std::uint64_t, msg::Role> role_of_;       // likewise
  std::string mismatch_;                             // a plant of another scenario, heard
  std::map<std::uint64_t, ControlSender> plants_;    // every other plant instance heard
  std::map<std::uint64_t, ControlSender> joiners_;   // every other process heard
  std::set<std::uint64_t> others_;                   // participants of another run
  std::set<std::uint64_t> unreadable_;  // participants whose control messages were refused
  bool refused_ = false;
  // The barrier's.
  std::vector<std::function<void()>> holds_;  // WhileWaiting
  struct Need {
    std::function<int()> matched;
    std::string topic;
    int at_least = 1;
  };
  std::vector<Need> needs_;  // NeedsWriter
  // Its side.
  std::unique_ptr<PlantAdmission> admission_;  // the plant's
  std::unique_ptr<JoinerBinding> binding_;     // a joiner's
};

}  // namespace roadrig::node
