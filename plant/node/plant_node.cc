#include "plant/node/plant_node.h"

#include <time.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <vector>

#include "plant/integrator/stepper.h"
#include "plant/node/adapters.h"
#include "plant/node/step_buffer.h"
#include "runtime/barrier.h"
#include "runtime/deferred_log.h"
#include "runtime/header.h"
#include "runtime/lifecycle.h"
#include "runtime/log.h"
#include "runtime/producer.h"
#include "runtime/status.h"

namespace roadrig::plant_node {

namespace {

using namespace std::chrono_literals;

// The report's histogram bins (node::kReportBinEdgesUs) of `h`.
std::array<std::uint64_t, node::kReportBins> Bins(const node::DurationHistogram& h) {
  std::array<std::uint64_t, node::kReportBins> bins{};
  std::uint64_t below = 0;
  for (std::size_t i = 0; i < node::kReportBinEdgesUs.size(); ++i) {
    const std::uint64_t n = h.CountBelowUs(node::kReportBinEdgesUs[i]);
    bins[i] = n - below;
    below = n;
  }
  bins.back() = h.count() - below;
  return bins;
}

msg::InputAccount ToAccount(const GateCounts& c) {
  msg::InputAccount a;
  a.late(c.late);
  a.held(c.held);
  a.max_hold(c.max_hold);
  a.late_arrivals(c.late_arrivals);
  a.duplicates(c.duplicates);
  a.first_held(c.first_held);
  a.bad(c.bad);
  a.conflicts(c.conflicts);
  return a;
}

std::int64_t WallNs() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

// A line of the plant's loop as plain data; the deferred log's thread makes its text, so that
// the real-time loop neither formats nor allocates to log.
struct LoopLine {
  enum Kind : std::uint8_t {
    kMissed,         // a deadline missed: `number` microseconds late
    kHeld,           // `topic` began to be held
    kForeignRun,     // a sample of run `run_id`
    kLateArrival,    // a sample of a step already held
    kSwitchArrival,  // a new owner's sample of a step integrated from the one before
    kRefused,        // `refusal`
    kFromThePast,    // a step before `due`
    kBeyondWindow,   // a step beyond the window
    kPeer,           // a peer event: `topic` is its text, `number` the wall clock (ns)
    kUnadmitted,     // a sample from a writer of participant `number` the plant did not admit
    kConflict,       // a second, different sample of a step
  };
  Kind kind = kMissed;
  const char* topic = "";  // static text
  std::uint64_t step = 0;
  std::uint64_t due = 0;
  std::int64_t number = 0;
  std::uint64_t suppressed = 0;  // lines like it left out before it
  Refusal refusal;
  std::array<char, 33> run_id{};
};

void WriteLoopLine(const LoopLine& l, std::uint64_t dropped, const std::string& run_id) {
  if (dropped > 0) log::Warn("({} lines of the plant's loop lost: its log was full)", dropped);
  if (l.suppressed > 0) log::Warn("({} more like the next not shown)", l.suppressed);
  switch (l.kind) {
    case LoopLine::kMissed:
      log::Warn("deadline of step {} missed by {} us", l.step, l.number);
      break;
    case LoopLine::kHeld:
      log::Warn("event at step {}: {} held (its sample was missing or refused)", l.step, l.topic);
      break;
    case LoopLine::kForeignRun:
      log::Warn("{}: a sample of run '{}' refused (this is run '{}')", l.topic, l.run_id.data(),
                run_id);
      break;
    case LoopLine::kLateArrival:
      log::Warn("{}: step {} arrived after its deadline (the step was held)", l.topic, l.step);
      break;
    case LoopLine::kSwitchArrival:
      log::Info(
          "{}: step {} of the new owner came after the step was integrated from the one before "
          "(the switch of drivers; a late arrival, not refused)",
          l.topic, l.step);
      break;
    case LoopLine::kConflict:
      log::Warn(
          "{}: step {}: two different samples (two writers, or one that changed its mind); "
          "neither integrated, the input policy covers the step, counted as a conflict",
          l.topic, l.step);
      break;
    case LoopLine::kUnadmitted:
      log::Warn(
          "{}: step {} from a writer this run did not admit (participant {:016x}: not the {} "
          "that joined at the start, another run's or a stray publisher); refused, counted as "
          "foreign, never integrated",
          l.topic, l.step, static_cast<std::uint64_t>(l.number), l.topic);
      break;
    case LoopLine::kRefused:
      log::Warn("{}: step {}: {}; refused, not integrated", l.topic, l.step,
                RefusalText(l.refusal));
      break;
    case LoopLine::kFromThePast:
      log::Warn("{}: step {}: from the past (step {} is due); refused, not integrated", l.topic,
                l.step, l.due);
      break;
    case LoopLine::kBeyondWindow:
      log::Warn("{}: step {}: beyond the window of 4096 steps; refused, not integrated", l.topic,
                l.step);
      break;
    case LoopLine::kPeer:
      log::Warn("event at step {}: {} (wall {} ns)", l.step, l.topic, l.number);
      break;
  }
}

using LoopLog = log::DeferredLog<LoopLine, std::function<void(const LoopLine&, std::uint64_t)>>;

// At most 5 lines of one kind, then one a second with the number left out, so that a peer
// sending garbage at 1 kHz cannot flood the log (or the plant's time).
class RateLimit {
 public:
  /// Whether a line is due now; if so, `line->suppressed` is how many were left out before it.
  bool Due(runtime::TimePoint now, LoopLine* line) {
    if (printed_ < 5 || now - last_ >= 1s) {
      last_ = now;
      line->suppressed = suppressed_;
      suppressed_ = 0;
      ++printed_;
      return true;
    }
    ++suppressed_;
    return false;
  }

 private:
  std::uint64_t printed_ = 0;
  std::uint64_t suppressed_ = 0;
  runtime::TimePoint last_;
};

// The communicating half of the plant's exchange step (the integration is the computing half,
// plant::ExchangeStepper): publishes the state the plant has reached, then takes the road and
// driver samples of the step it is asked for: in lockstep it blocks until they arrived (or were
// refused); in real time it sleeps to the step's absolute deadline and takes what is there, the
// input policy covering the rest.
class TopicExchange {
 public:
  TopicExchange(runtime::Bus* bus, const plant::Model& model, const node::NodeOptions& options,
                const PlantRun& run, std::int64_t exchange_step_ns,
                runtime::Writer<msg::VehicleState>* state, runtime::Reader<msg::RoadSample>* road,
                runtime::Reader<msg::DriverCommand>* driver,
                runtime::Writer<msg::Progress>* progress, node::StatusReporter* status)
      : bus_(bus),
        model_(model),
        options_(options),
        run_(run),
        step_ns_(exchange_step_ns),
        state_(state),
        road_(road),
        driver_(driver),
        progress_(progress),
        status_(status),
        roads_("road", 4096, run.policy, true),
        drivers_("driver", 4096, run.policy),
        road_watch_(node::VanishWatch::For(&bus->clock(), options.realtime)),
        driver_watch_(node::VanishWatch::For(&bus->clock(), options.realtime)),
        final_step_(
            static_cast<std::uint64_t>(plant::WholeSteps(run.duration_s, run.exchange_step_s))) {
    status_->SetExtra([this](msg::ProcessStatus* s) { FillStatus(s); });
    if (options.realtime) progress_every_ = 8;
  }

  /// The samples of step k (as the input policy resolved them), after publishing the state of
  /// step k - 1, `latest` (nothing before step 1). False once the run cannot go on (error()).
  bool Gather(std::uint64_t k, const plant::StateVector& latest, plant::InputSample* sample) {
    *sample = Sample(k, latest);
    return error_.empty();
  }

  const std::string& error() const { return error_; }

 private:
  plant::InputSample Sample(std::uint64_t k, const plant::StateVector& latest) {
    if (!error_.empty()) return last_;
    if (bus_->stop_requested()) {  // checked every step, not only while waiting
      error_ = "stopped";
      return last_;
    }
    const auto step = static_cast<std::uint64_t>(k);
    step_ = step;
    // The integration since the last sample is this process's compute time of a step.
    if (k >= 1) status_->Measure(step);
    // Communicate first: the state of step k - 1 (the closed-loop driver answers it with k).
    const auto publish_start = bus_->clock().Now();
    if (k >= 1) PublishState(step - 1, latest);
    if (!error_.empty()) return last_;
    publish_.Add(bus_->clock().Now() - publish_start);
    status_->Tick();  // after the state (the driver waits for it), before the deadline's sleep
    if (options_.realtime) {
      if (k == 0) {
        clock_.emplace(&bus_->clock(),
                       bus_->clock().Now() + std::chrono::nanoseconds(
                                                 std::llround(run_.realtime.start_delay_s * 1e9)),
                       step_ns_);
      }
      bool missed = false;
      const std::chrono::nanoseconds late = clock_->SleepUntil(step, &missed);
      lateness_.Add(late);
      if (missed) {
        ++misses_;
        LoopLine line;
        if (miss_limit_.Due(bus_->clock().Now(), &line)) {
          line.kind = LoopLine::kMissed;
          line.step = step;
          line.number = late.count() / 1000;
          loop_log_.Post(line);
        }
      }
      Drain();
      WatchPeers(step);
    } else if (!Await(step)) {
      return last_;
    }
    if (!Resolve(step)) return last_;
    status_->BeginStep();
    return last_;
  }

 public:
  /// The state of the last step, after the loop, and the progress to it.
  void PublishFinal(std::uint64_t step, const plant::StateVector& x) {
    PublishState(step, x);
    if (error_.empty() && step % progress_every_ != 0) PublishProgress(step);
  }

  /// The account of the run so far.
  msg::PlantReport Report(std::uint64_t step) const {
    msg::PlantReport r;
    r.header(msg::MakeHeader(options_.run_id, step, step_ns_, msg::kRolePlant));
    r.clock(options_.realtime ? 2 : 1);
    r.on_missing(run_.policy.hold ? 1 : 2);
    r.max_held_steps(run_.policy.max_held_steps);
    r.road(ToAccount(roads_.counts()));
    r.driver(ToAccount(drivers_.counts()));
    r.deadline_misses(misses_);
    r.lateness_p50_us(lateness_.QuantileUs(0.5));
    r.lateness_p99_us(lateness_.QuantileUs(0.99));
    r.lateness_max_us(lateness_.MaxUs());
    r.lateness_bins(Bins(lateness_));
    const node::DurationHistogram& compute = status_->times();
    r.compute_p50_us(compute.QuantileUs(0.5));
    r.compute_p99_us(compute.QuantileUs(0.99));
    r.compute_max_us(compute.MaxUs());
    r.compute_bins(Bins(compute));
    r.steps(lateness_.count() > 0 ? lateness_.count() : compute.count());
    r.hold_starts(hold_starts_);
    r.events(static_cast<std::uint32_t>(event_count_));
    r.event(events_);
    r.driver_owner_changes(static_cast<std::uint32_t>(owner_changes_));
    r.driver_owners(owners_);
    r.source_count(static_cast<std::uint32_t>(source_count_));
    r.sources(sources_);
    return r;
  }

  /// A required monitor: the run fails once fewer than `readers` readers of the state topic
  /// (those matched at the start) are left, checked with the progress (a reader's match ends
  /// when its participant's lease does: its process or host is gone).
  void RequireStateReaders(int readers) { required_state_readers_ = readers; }

  /// Whether a sample of `role` from `participant` comes from a process of the run
  /// (node::Control::Admitted); without it, every writer's samples are taken.
  void AdmitOnly(std::function<bool(std::uint64_t participant, std::uint32_t role)> admitted) {
    admitted_ = std::move(admitted);
  }
  /// What the process of `participant` said it is, for the report's sources
  /// (node::Control::Identify); without it, every source is "unknown".
  void IdentifyWith(
      std::function<bool(std::uint64_t participant, std::uint32_t role, msg::InputSource*)> f) {
    identify_ = std::move(f);
  }

  /// False with error() when fewer than `required` (default: those of RequireStateReaders)
  /// readers of the state topic are matched.
  bool StateReadersThere(std::uint64_t step, int required = -1) {
    if (required < 0) required = required_state_readers_;
    if (required == 0) return true;
    const int matched = state_->matched();
    if (matched >= required) return true;
    error_ = "a reader of the state topic vanished by step " + std::to_string(step) + " (" +
             std::to_string(matched) + " of " + std::to_string(required) +
             " left): the monitor's process or host is gone, and the run's recording is "
             "incomplete";
    return false;
  }

  /// Waits until the loop's log lines so far are written.
  void WaitForLog() { loop_log_.Drain(); }

  const node::DurationHistogram& lateness() const { return lateness_; }
  /// The step the source was last asked for.
  std::uint64_t step() const { return step_; }
  const node::DurationHistogram& publish() const { return publish_; }
  std::uint64_t misses() const { return misses_; }

 private:
  void FillStatus(msg::ProcessStatus* s) const {
    s->deadline_misses(misses_);
    s->lateness_p50_us(lateness_.QuantileUs(0.5));
    s->lateness_p99_us(lateness_.QuantileUs(0.99));
    s->lateness_max_us(lateness_.MaxUs());
    s->held_steps(roads_.counts().held + drivers_.counts().held);
    s->bad_samples(roads_.counts().BadTotal() + drivers_.counts().BadTotal());
    s->events(event_count_);
    s->last_event(last_event_);
  }

  // `what`: static text, but for the policy's stop (the run's error).
  void Event(std::uint64_t step, std::uint32_t kind, std::uint32_t role, const char* what) {
    msg::RunEvent e;
    e.step(step);
    e.kind(kind);
    e.role(role);
    e.wall_ns(
        std::chrono::duration_cast<std::chrono::nanoseconds>(bus_->clock().Now().time_since_epoch())
            .count());
    if (kind == msg::kEventHoldBegan) {
      // May come often (a closed-loop driver late now and then): counted, logged at a limited
      // rate, not stored, so that the events that matter keep their places.
      ++hold_starts_;
      LoopLine line;
      if (hold_limit_.Due(bus_->clock().Now(), &line)) {
        line.kind = LoopLine::kHeld;
        line.step = step;
        line.topic = what;
        loop_log_.Post(line);
      }
      return;
    }
    if (event_count_ < events_.size()) events_[event_count_] = e;
    ++event_count_;
    last_event_ = e;
    // The wall clock in the log, so that a test (or an operator) can compare with a kill. Rare
    // (a peer lost or back, the policy's stop): logged and published at once. The policy's stop
    // ends the loop: its line (the run's error) is written before the role reports the failure.
    if (kind == msg::kEventPolicyStop) {
      loop_log_.Drain();
      log::Warn("event at step {}: {} (wall {} ns)", step, what, WallNs());
      status_->PublishNow();
      return;
    }
    LoopLine line;
    line.kind = LoopLine::kPeer;
    line.step = step;
    line.topic = what;
    line.number = WallNs();
    loop_log_.Post(line);
    status_->PublishNow();
  }

  void PublishState(std::uint64_t step, const plant::StateVector& x) {
    plant::Inputs in{last_.delta_rad, last_.u_m, last_.ud_m_per_s};
    plant::Outputs y;
    plant::CalcOutputs(model_, x, in, &y);
    const plant::StepSample s{static_cast<std::int64_t>(step), 0.0, x, in, y};
    const msg::VehicleState v =
        ToVehicleState(s, msg::MakeHeader(options_.run_id, step, step_ns_, msg::kRolePlant));
    // Back-pressure from a slow monitor blocks here (lockstep; in real time the writer keeps
    // the last 1024 and never blocks); a write that times out is tried again while the readers
    // are there.
    while (!state_->Write(v)) {
      // A reader that died holds the history until its participant's lease ends; a vanished
      // input peer is found sooner by its liveliness.
      if (PeerVanished(step)) return;
      if (bus_->stop_requested() || state_->matched() == 0) {
        error_ = "cannot publish the state of step " + std::to_string(step) +
                 (state_->matched() == 0 ? ": its readers are gone" : "");
        return;
      }
    }
    if (step % progress_every_ == 0) {
      // Not at the last step: an answering driver leaves once it answered the state before, and
      // the end of the run counts the monitors' readers then (PlantRole::Finish). Checked at the
      // last step, a run of N steps, N a multiple of the progress interval, would fail here,
      // blaming its monitor.
      if (step < final_step_) {
        if (!StateReadersThere(step)) return;
        NoteStateReaders(step);
      }
      PublishProgress(step);
    }
  }

  // An optional monitor (no required readers): one that leaves is an event, and the run goes
  // on; one that joins later counts from then on.
  void NoteStateReaders(std::uint64_t step) {
    if (required_state_readers_ > 0) return;
    const int matched = state_->matched();
    if (matched < state_readers_seen_) {
      Event(step, msg::kEventPeerVanished, msg::kRoleMonitor,
            "a reader of the state topic left (a monitor's process or host is gone); the run "
            "goes on without it");
    }
    state_readers_seen_ = matched;
  }

  // Keep last 1: never blocks on a reader.
  void PublishProgress(std::uint64_t step) {
    msg::Progress p;
    p.header(msg::MakeHeader(options_.run_id, step, step_ns_, msg::kRolePlant));
    progress_->Write(p);
  }

  // Checks a sample and offers it to its gate: refused ones are counted by kind, logged at a
  // limited rate and never integrated (the policy covers their step).
  template <class Sample>
  void Admit(const Sample& s, const runtime::SampleInfo& info, std::uint32_t role,
             InputGate<Sample>* gate, std::array<RateLimit, kBadKinds>* limits,
             node::VanishWatch* watch, const char* topic) {
    const std::uint64_t step = s.header().step();
    LoopLine line;
    line.topic = topic;
    line.step = step;
    // Inputs only from the processes the plant took into the run (node::Control::Admitted):
    // a publisher that claims the run's id and hash is not one of them.
    if (admitted_ && !admitted_(info.participant, role)) {
      gate->OfferUnadmitted();
      if ((*limits)[msg::kBadForeign].Due(bus_->clock().Now(), &line)) {
        line.kind = LoopLine::kUnadmitted;
        line.number = static_cast<std::int64_t>(info.participant);
        loop_log_.Post(line);
      }
      return;
    }
    if (msg::RunId(s.header()) != options_.run_id) {
      gate->OfferForeign();
      if ((*limits)[msg::kBadRunId].Due(bus_->clock().Now(), &line)) {
        line.kind = LoopLine::kForeignRun;
        const auto& id = s.header().run_id();
        std::copy(id.begin(), id.end(), line.run_id.begin());  // NUL-terminated by the 33rd
        loop_log_.Post(line);
      }
      return;
    }
    // Lockstep: a sample of the run proves its producer alive (a lapse of its liveliness ends
    // the run only when no sample came for the grace). Real time keeps the fast detection: the
    // samples queued ahead of a dead producer would otherwise hide it for their length.
    if (!options_.realtime) watch->Heard();
    const Refusal r = CheckValues(s, run_.policy);
    // Under ownership a sender other than the last integrated one's is a switch of owner: its
    // first samples may be for steps the plant integrated from the one before (a driver that
    // joined the run under way answers the states it had heard).
    const bool switching = role == msg::kRoleDriver && gate->last_origin() != 0 &&
                           info.participant != gate->last_origin();
    const Offered offered = gate->Offer(step, s, r.kind, info.participant, switching);
    if (offered.outcome == Offered::Outcome::kConflict) {
      if (conflict_limit_.Due(bus_->clock().Now(), &line)) {
        line.kind = LoopLine::kConflict;
        loop_log_.Post(line);
      }
      return;
    }
    if (offered.outcome == Offered::Outcome::kLateArrival) {
      if (late_limit_.Due(bus_->clock().Now(), &line)) {
        line.kind = switching ? LoopLine::kSwitchArrival : LoopLine::kLateArrival;
        loop_log_.Post(line);
      }
      return;
    }
    if (offered.outcome != Offered::Outcome::kRefused) return;
    const std::uint32_t kind = offered.refused_as;
    if (!(*limits)[kind].Due(bus_->clock().Now(), &line)) return;
    line.kind = r.kind >= 0             ? LoopLine::kRefused
                : kind == msg::kBadPast ? LoopLine::kFromThePast
                                        : LoopLine::kBeyondWindow;
    line.refusal = r;
    line.due = step_;
    loop_log_.Post(line);
  }

  // Every sample there, without blocking (real time).
  // At most kDrainMax of each topic per step, so that a peer flooding the topic cannot stretch
  // one step's work without bound (what is left waits for the next step).
  void Drain() {
    constexpr int kDrainMax = 1024;
    msg::RoadSample r;
    runtime::SampleInfo info;
    for (int i = 0; i < kDrainMax && road_->TryTake(&r, &info); ++i)
      Admit(r, info, msg::kRoleRoad, &roads_, &road_limits_, &road_watch_, "road");
    msg::DriverCommand d;
    for (int i = 0; i < kDrainMax && driver_->TryTake(&d, &info); ++i)
      Admit(d, info, msg::kRoleDriver, &drivers_, &driver_limits_, &driver_watch_, "driver");
  }

  // The samples of `step` by the policy; false with error_ when it stops the run.
  bool Resolve(std::uint64_t step) {
    msg::RoadSample r;
    msg::DriverCommand d;
    const bool late = options_.realtime;
    const std::uint64_t road_late = roads_.counts().late;
    const std::uint64_t driver_late = drivers_.counts().late;
    const bool ok =
        roads_.Resolve(step, late, &r, &error_) && drivers_.Resolve(step, late, &d, &error_);
    for (std::uint64_t i = road_late + driver_late;
         i < roads_.counts().late + drivers_.counts().late; ++i) {
      status_->CountLate();
    }
    if (!ok) {
      Event(step, msg::kEventPolicyStop, 0, error_.c_str());
      return false;
    }
    if (roads_.hold_run() == 1) {
      Event(step, msg::kEventHoldBegan, msg::kRoleRoad, "road");
    }
    if (drivers_.hold_run() == 1) {
      Event(step, msg::kEventHoldBegan, msg::kRoleDriver, "driver");
    }
    NoteDriverOwner(step, d.ownership_strength(), drivers_.last_origin());
    if (roads_.last_origin() != road_origin_) {
      road_origin_ = roads_.last_origin();
      if (road_origin_ != 0) SourceIndex(road_origin_, msg::kRoleRoad);
    }
    last_ = ToInputSample(r, d);
    return true;
  }

  // The owner of the driver topic as integrated: a new stretch where the process (or the
  // strength) of the command the plant uses changes; a held command keeps its sender's.
  void NoteDriverOwner(std::uint64_t step, std::uint32_t strength, std::uint64_t origin) {
    if (owner_changes_ > 0 && strength == owner_strength_ && origin == owner_origin_) return;
    if (owner_changes_ < owners_.size()) {
      owners_[owner_changes_].from_step(step);
      owners_[owner_changes_].strength(strength);
      owners_[owner_changes_].source(SourceIndex(origin, msg::kRoleDriver));
    }
    ++owner_changes_;
    owner_strength_ = strength;
    owner_origin_ = origin;
  }

  // The index in sources_ of the process of `origin` (runtime::SampleInfo::participant) as a
  // `role`, added when new (what it said it is: identify_). kNoSource for none (origin 0: held
  // before any sample) and once the table is full. Rare (a new owner or road), never per step.
  static constexpr std::uint32_t kNoSource = 0xFFFFFFFF;
  std::uint32_t SourceIndex(std::uint64_t origin, std::uint32_t role) {
    if (origin == 0) return kNoSource;
    for (std::size_t i = 0; i < source_count_; ++i) {
      if (source_origins_[i] == origin && sources_[i].role() == role) {
        return static_cast<std::uint32_t>(i);
      }
    }
    if (source_count_ == sources_.size()) return kNoSource;
    msg::InputSource& out = sources_[source_count_];
    if (!identify_ || !identify_(origin, role, &out)) {
      out = msg::InputSource();
      out.role(role);
      std::array<char, 32> unknown{};
      std::memcpy(unknown.data(), "unknown", 7);
      out.name(unknown);
    }
    source_origins_[source_count_] = origin;
    return static_cast<std::uint32_t>(source_count_++);
  }

  // Blocks until road and driver samples of `step` are held or refused, a peer vanished, or the
  // timeout (lockstep).
  bool Await(std::uint64_t step) {
    auto last_progress = bus_->clock().Now();
    const auto timeout = std::chrono::duration<double>(options_.peer_timeout_s);
    for (;;) {
      // Take only what the step needs: samples beyond it stay in the DDS history, whose bounded
      // size is what holds the producers back (back-pressure).
      if (!error_.empty()) return false;
      const bool have_road = roads_.Decided(step);
      const bool have_driver = drivers_.Decided(step);
      if (have_road && have_driver) return true;
      if (bus_->stop_requested()) {
        error_ = "stopped";
        return false;
      }
      // A vanished peer ends the run, named: its writer's liveliness (200 ms lease,
      // docs/fast-dds.md) is lost, or its participant is gone.
      if (PeerVanished(step)) return false;
      if (bus_->clock().Now() - last_progress > timeout) {
        error_ = std::string("no ") + (have_road ? "driver" : "road") + " sample for step " +
                 std::to_string(step) + " within " + std::to_string(options_.peer_timeout_s) + " s";
        return false;
      }
      // Block on whichever is missing (a WaitSet inside Take), 100 ms at a time; the samples of a
      // writer arrive in order, so what is taken is never beyond the step.
      if (!have_road) {
        msg::RoadSample s;
        runtime::SampleInfo info;
        if (road_->Take(&s, 100ms, &info)) {
          Admit(s, info, msg::kRoleRoad, &roads_, &road_limits_, &road_watch_, "road");
          last_progress = bus_->clock().Now();
        }
      } else {
        msg::DriverCommand s;
        runtime::SampleInfo info;
        if (driver_->Take(&s, 100ms, &info)) {
          Admit(s, info, msg::kRoleDriver, &drivers_, &driver_limits_, &driver_watch_, "driver");
          last_progress = bus_->clock().Now();
        }
      }
    }
  }

  // Lockstep: a road or driver that vanished (node::VanishWatch) ends the run.
  bool PeerVanished(std::uint64_t step) {
    if (options_.realtime) return false;  // the input policy's, see WatchPeers
    const bool road_gone = road_watch_.Vanished(road_->alive_writers(), road_->matched());
    const bool driver_gone = driver_watch_.Vanished(driver_->alive_writers(), driver_->matched());
    if (!road_gone && !driver_gone) return false;
    error_ = std::string("the ") + (road_gone ? "road" : "driver") + " process vanished (" +
             (road_gone ? road_watch_ : driver_watch_).why() + ") at step " + std::to_string(step);
    return true;
  }

  // Real time: a vanished peer is an event (its steps are held by the policy meanwhile), and so
  // is its return.
  void WatchPeers(std::uint64_t step) {
    Watch(step, road_->alive_writers(), road_->matched(), &road_watch_, &road_gone_, msg::kRoleRoad,
          "the road vanished (its writer lost liveliness or left)", "the road is back");
    Watch(step, driver_->alive_writers(), driver_->matched(), &driver_watch_, &driver_gone_,
          msg::kRoleDriver, "the driver vanished (its writer lost liveliness or left)",
          "the driver is back");
  }
  void Watch(std::uint64_t step, int alive, int matched, node::VanishWatch* watch, bool* gone,
             std::uint32_t role, const char* vanished, const char* back) {
    if (watch->Vanished(alive, matched)) {
      if (!*gone) {
        *gone = true;
        Event(step, msg::kEventPeerVanished, role, vanished);
      }
    } else if (*gone && alive > 0) {
      *gone = false;
      Event(step, msg::kEventPeerRejoined, role, back);
    }
  }

  std::function<bool(std::uint64_t, std::uint32_t)> admitted_;
  runtime::Bus* bus_;
  const plant::Model& model_;
  const node::NodeOptions& options_;
  const PlantRun& run_;
  std::int64_t step_ns_;
  runtime::Writer<msg::VehicleState>* state_;
  runtime::Reader<msg::RoadSample>* road_;
  runtime::Reader<msg::DriverCommand>* driver_;
  runtime::Writer<msg::Progress>* progress_;
  node::StatusReporter* status_;
  InputGate<msg::RoadSample> roads_;
  InputGate<msg::DriverCommand> drivers_;
  std::uint64_t step_ = 0;  // the step last asked for: the one due
  // Real time: the open-loop producers' window moves on every 8 steps, so that they publish a
  // few samples at a time: a burst of 64 road samples every 64 ms (the lockstep setting) makes
  // the closed-loop driver's answer late at every burst.
  std::uint64_t progress_every_ = node::kProgressEvery;
  std::array<RateLimit, kBadKinds> road_limits_;  // per kind of refusal
  std::array<RateLimit, kBadKinds> driver_limits_;
  plant::InputSample last_;
  std::string error_;
  node::VanishWatch road_watch_;
  node::VanishWatch driver_watch_;
  const std::uint64_t final_step_;  // N: the state of the last step
  bool road_gone_ = false;
  bool driver_gone_ = false;
  std::optional<DeadlineClock> clock_;
  node::DurationHistogram lateness_;
  node::DurationHistogram publish_;  // publishing the state of a step (and its progress)
  std::uint64_t misses_ = 0;
  RateLimit miss_limit_;
  RateLimit late_limit_;
  RateLimit conflict_limit_;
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
  std::function<bool(std::uint64_t, std::uint32_t, msg::InputSource*)> identify_;
  int required_state_readers_ = 0;
  int state_readers_seen_ = 0;  // NoteStateReaders
  // Last: destroyed first, writing what is left while everything it names exists.
  LoopLog loop_log_{[this](const LoopLine& l, std::uint64_t dropped) {
    WriteLoopLine(l, dropped, options_.run_id);
  }};
};

// The plant role: the start-up barrier (every peer ready with the run's parameter hash, every
// reader of its topics matched), then one exchange step at a time (communicate: publish the state
// of step k and gather the samples of k + 1, those of k gathered the step before; compute:
// integrate [t_k, t_k+1] with both, never touching the network), then the state of N, the
// account, the metrics and the end.
class PlantRole final : public runtime::Role {
 public:
  PlantRole(const node::NodeOptions& options, const PlantRun& run)
      : options_(options),
        run_(run),
        steps_(plant::WholeSteps(run.duration_s, run.exchange_step_s)),
        step_ns_(static_cast<std::int64_t>(std::llround(run.exchange_step_s * 1e9))) {}

  void Configure(runtime::Bus* bus) override {
    bus_ = bus;
    control_ = node::Control::Create(bus, msg::kRolePlant, run_.parameter_hash,
                                     static_cast<std::uint64_t>(steps_), step_ns_,
                                     msg::kReadsRoad | msg::kReadsDriver, options_.realtime);
    control_->Apply(options_);
    state_ = std::make_unique<runtime::Writer<msg::VehicleState>>(bus);
    metrics_ = std::make_unique<runtime::Writer<msg::RunMetrics>>(bus);
    road_ = std::make_unique<runtime::Reader<msg::RoadSample>>(bus);
    driver_ = std::make_unique<runtime::Reader<msg::DriverCommand>>(bus);
    // Before its start no input of this run exists (its producers wait for the start): what
    // comes is another run's on this run id, dropped at the barrier so that its writers are not
    // held up by this plant (docs/protocol.md, "One run per run id").
    const auto started = [c = control_.get()](std::uint64_t /*participant*/) {
      return c->started();
    };
    road_->AcceptOnly(started);
    driver_->AcceptOnly(started);
    control_->WhileWaiting([this] {
      road_->Hold();
      driver_->Hold();
    });
    control_->NeedsWriter([this] { return road_->matched(); }, "a writer of the road topic");
    control_->NeedsWriter([this] { return driver_->matched(); }, "a writer of the driver topic");
    progress_ = std::make_unique<runtime::Writer<msg::Progress>>(bus);
    report_ = std::make_unique<runtime::Writer<msg::PlantReport>>(bus);
    status_ = node::StatusReporter::Create(bus, msg::kRolePlant, step_ns_);
    // The integration, checked before anything is announced: a grid that does not fit fails.
    std::string error;
    stepper_ = plant::ExchangeStepper::Create(
        *run_.model, {run_.integration, run_.exchange_step_s, run_.duration_s}, &error);
    if (!stepper_) throw runtime::Error(error);
    stepper_->Reset(plant::StateVector::Zero());  // docs/model.md 4: x(0) = 0
    if (options_.realtime) {
      // After every entity (and the shared-memory segments) exists: a small RLIMIT_MEMLOCK then
      // fails here, as a warning, not in the participant's creation.
      const runtime::SchedulingRequest sched =
          PlantScheduling(run_.realtime, options_.normal_scheduler);
      const std::vector<std::string> warnings = runtime::LockMemory(sched);
      for (const std::string& w : warnings) log::Warn("{}", w);
      log::Info("real time: {}", runtime::CurrentScheduling());
    }
  }

  bool Activate(std::string* error) override {
    // Every peer ready with our parameter hash, in any start order (runtime/barrier.h).
    const bool ready =
        run_.wait_for_monitor
            ? node::LeadReady(options_, control_.get(), status_.get(),
                              {msg::kRoleRoad, msg::kRoleDriver, msg::kRoleMonitor}, error)
            : node::LeadReady(options_, control_.get(), status_.get(),
                              {msg::kRoleRoad, msg::kRoleDriver}, error);
    // Every process that reads the state (or progress) topic matched before the first state.
    if (!ready ||
        !node::AwaitReaders(options_, control_.get(), state_.get(), msg::kReadsState,
                            "the state topic", error) ||
        !node::AwaitReaders(options_, control_.get(), progress_.get(), msg::kReadsProgress,
                            "the progress topic", error)) {
      return Barrier(*error, error);
    }
    node::LeadStart(control_.get(), status_.get());
    loop_start_ = bus_->clock().Now();
    exchange_.emplace(bus_, *run_.model, options_, run_, step_ns_, state_.get(), road_.get(),
                      driver_.get(), progress_.get(), status_.get());
    if (run_.wait_for_monitor) exchange_->RequireStateReaders(control_->Readers(msg::kReadsState));
    exchange_->AdmitOnly([this](std::uint64_t participant, std::uint32_t role) {
      return control_->Admitted(participant, role);
    });
    exchange_->IdentifyWith(
        [this](std::uint64_t participant, std::uint32_t role, msg::InputSource* out) {
          return control_->Identify(participant, role, out);
        });
    if (!exchange_->Gather(0, stepper_->state(), &at_k1_)) {
      *error = exchange_->error();
      return false;
    }
    return true;
  }

  StepResult Step(std::string* error) override {
    if (k_ >= steps_) return StepResult::kDone;
    if ((k_ & (kHearEvery - 1)) == 0 && !HearOthers(error)) return StepResult::kFailed;
    at_k_ = at_k1_;
    if (!exchange_->Gather(static_cast<std::uint64_t>(k_ + 1), stepper_->state(), &at_k1_)) {
      exchange_->WaitForLog();  // the loop's lines before the failure's
      *error = exchange_->error();
      return StepResult::kFailed;
    }
    if (!stepper_->Advance(at_k_, at_k1_)) {
      *error = stepper_->error();
      return StepResult::kFailed;
    }
    ++k_;
    return StepResult::kContinue;
  }

  bool Finish(std::string* error) override {
    exchange_->WaitForLog();  // the loop's lines before the end's
    const plant::SimulationResult result = stepper_->Finish();
    if (!result.ok) {
      *error = result.error;
      return false;
    }
    const auto n = static_cast<std::uint64_t>(steps_);
    status_->EndStep(n);  // the last step's integration
    exchange_->PublishFinal(n, result.final_state);
    if (!exchange_->error().empty()) {
      *error = exchange_->error();
      return false;
    }
    report_->Write(exchange_->Report(n));
    metrics_->Write(ToRunMetrics(result.metrics,
                                 msg::MakeHeader(options_.run_id, n, step_ns_, msg::kRolePlant)));
    // Every state acknowledged by every reader the run requires (its monitor), or the run failed.
    // (An answering driver may have gone once it answered the last state: the monitors count.)
    const bool states_acknowledged = state_->Flush(5s);
    if (run_.wait_for_monitor &&
        !exchange_->StateReadersThere(n, control_->Readers(msg::kReadsState, msg::kRoleMonitor))) {
      *error = exchange_->error();
      return false;
    }
    if (!states_acknowledged && run_.wait_for_monitor) {
      *error = "the last states were not acknowledged by every reader within 5 s (the monitor?)";
      return false;
    }
    progress_->Flush(5s);
    report_->Flush(5s);
    metrics_->Flush(5s);
    // Done (every state of 0..N published) before the end, so the monitor hears it first.
    status_->Set(node::kStatusDone, n + 1);
    status_->Flush();
    control_->Announce(node::kEnd);
    return true;
  }

  // Lets the peers hear the end before the participant goes. The outcome is final by now: the
  // peers leave meanwhile, and a Fast DDS assertion their leaving may trip (docs/fast-dds.md,
  // "A known race") cannot fail the run.
  void AfterEnd() override {
    std::string ignored;
    control_->Pump(200ms, &ignored);
    PrintDone();
  }

  bool Refused() const override { return control_ != nullptr && control_->refused(); }
  bool Rejoin() const override { return control_ != nullptr && control_->rejoin(); }

  // The control messages of the others during the run: a plant that started on this run id
  // before this one (neither heard the other at the barrier) takes it, and this one gives way
  // (Control::FromPlant). Other errors of a peer's message end nothing here (the exchange
  // watches the peers).
  static constexpr std::int64_t kHearEvery = 256;
  bool HearOthers(std::string* error) {
    std::string heard;
    if (control_->Pump(std::chrono::milliseconds(0), &heard) || !control_->refused()) return true;
    *error = heard;
    return false;
  }

  void OnFailure(const std::string& /*error*/) override {
    if (!control_) return;  // failed in Configure: nothing announced
    // The account so far before the abort, so that the monitor has it when it hears the abort.
    if (exchange_) {
      exchange_->WaitForLog();  // the loop's lines before the failure's
      report_->Write(exchange_->Report(exchange_->step()));
      report_->Flush(250ms);
    }
    status_->Set(node::kStatusFailed);
    control_->Announce(node::kAbort);
  }

  void Shutdown() override {
    exchange_.reset();
    stepper_.reset();
    status_.reset();
    report_.reset();
    progress_.reset();
    driver_.reset();
    road_.reset();
    metrics_.reset();
    state_.reset();
    control_.reset();
  }

 private:
  static bool Barrier(const std::string& what, std::string* error) {
    *error = "start-up barrier: " + what;
    return false;
  }

  void PrintDone() const {
    const double loop_s = std::chrono::duration<double>(bus_->clock().Now() - loop_start_).count();
    const TopicExchange& x = *exchange_;
    if (options_.realtime) {
      std::printf(
          "roadrig plant: run %s done, %lld exchange steps in real time, %.3f s; deadline misses "
          "%llu, lateness p50 %.0f us, p99 %.0f us, max %.0f us; publishing a state p50 %.0f us, "
          "p99 %.0f us, max %.0f us\n",
          options_.run_id.c_str(), steps_, loop_s, static_cast<unsigned long long>(x.misses()),
          x.lateness().QuantileUs(0.5), x.lateness().QuantileUs(0.99), x.lateness().MaxUs(),
          x.publish().QuantileUs(0.5), x.publish().QuantileUs(0.99), x.publish().MaxUs());
    } else {
      std::printf(
          "roadrig plant: run %s done, %lld exchange steps, lockstep loop %.3f s (%.0f steps/s)\n",
          options_.run_id.c_str(), steps_, loop_s, static_cast<double>(steps_) / loop_s);
    }
  }

  const node::NodeOptions options_;  // a copy: the maker's options die with its call
  const PlantRun& run_;
  const long long steps_;
  const std::int64_t step_ns_;
  runtime::Bus* bus_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Writer<msg::VehicleState>> state_;
  std::unique_ptr<runtime::Writer<msg::RunMetrics>> metrics_;
  std::unique_ptr<runtime::Reader<msg::RoadSample>> road_;
  std::unique_ptr<runtime::Reader<msg::DriverCommand>> driver_;
  std::unique_ptr<runtime::Writer<msg::Progress>> progress_;
  std::unique_ptr<runtime::Writer<msg::PlantReport>> report_;
  std::unique_ptr<node::StatusReporter> status_;
  std::unique_ptr<plant::ExchangeStepper> stepper_;
  std::optional<TopicExchange> exchange_;
  runtime::TimePoint loop_start_;
  long long k_ = 0;  // the step the stepper has reached
  plant::InputSample at_k_;
  plant::InputSample at_k1_;
};

}  // namespace

int RunPlant(runtime::Bus* bus, const node::NodeOptions& options, const PlantRun& run) {
  PlantRole role(options, run);
  return runtime::RunRole(&role, bus);
}

runtime::RoleMaker PlantRoleMaker(const node::NodeOptions& options, const PlantRun& run) {
  return runtime::MakerOf<PlantRole>(options, run);
}

}  // namespace roadrig::plant_node
