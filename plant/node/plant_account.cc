#include "plant/node/plant_account.h"

#include <time.h>

#include <cstring>

#include "runtime/header.h"
#include "runtime/log.h"

namespace roadrig::plant_node {

namespace {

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

// The index in the report's sources of none: origin 0 (held before any sample), or the table
// full.
constexpr std::uint32_t kNoSource = 0xFFFFFFFF;

}  // namespace

PlantAccount::PlantAccount(const LoopSettings& settings, const runtime::Clock* clock,
                           node::StatusReporter* status, LoopLog* log)
    : settings_(settings), clock_(clock), status_(status), log_(log) {}

void PlantAccount::Event(std::uint64_t step, const LoopEvent& event) {
  msg::RunEvent e;
  e.step(step);
  e.kind(event.kind);
  e.role(event.role);
  e.wall_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(clock_->Now().time_since_epoch())
                .count());
  if (event.kind == msg::kEventHoldBegan) {
    // May come often (a closed-loop driver late now and then): counted, logged at a limited
    // rate, not stored, so that the events that matter keep their places.
    ++hold_starts_;
    LoopLine line;
    if (hold_limit_.Due(clock_->Now(), &line)) {
      line.kind = LoopLine::kHeld;
      line.step = step;
      line.topic = event.what;
      log_->Post(line);
    }
    return;
  }
  if (event_count_ < events_.size()) events_[event_count_] = e;
  ++event_count_;
  last_event_ = e;
  // The wall clock in the log, so that a test (or an operator) can compare with a kill. Rare
  // (a peer lost or back, the policy's stop): logged and published at once. The policy's stop
  // ends the loop: its line (the run's error) is written before the role reports the failure.
  if (event.kind == msg::kEventPolicyStop) {
    log_->Drain();
    log::Warn("event at step {}: {} (wall {} ns)", step, event.what, WallNs());
    status_->PublishNow();
    return;
  }
  LoopLine line;
  line.kind = LoopLine::kPeer;
  line.step = step;
  line.topic = event.what;
  line.number = WallNs();
  log_->Post(line);
  status_->PublishNow();
}

void PlantAccount::NoteInputs(std::uint64_t step, const InputResolution& r) {
  if (r.road_hold_run == 1) Event(step, {msg::kEventHoldBegan, msg::kRoleRoad, "road"});
  if (r.driver_hold_run == 1) Event(step, {msg::kEventHoldBegan, msg::kRoleDriver, "driver"});
  NoteDriverOwner(step, r.driver_strength, r.driver_origin);
  if (r.road_origin != road_origin_) {
    road_origin_ = r.road_origin;
    if (road_origin_ != 0) SourceIndex(road_origin_, msg::kRoleRoad);
  }
}

void PlantAccount::NoteMiss(std::uint64_t step, std::chrono::nanoseconds late) {
  ++misses_;
  LoopLine line;
  if (miss_limit_.Due(clock_->Now(), &line)) {
    line.kind = LoopLine::kMissed;
    line.step = step;
    line.number = late.count() / 1000;
    log_->Post(line);
  }
}

// The owner of the driver topic as integrated: a new stretch where the process (or the strength)
// of the command the plant uses changes; a held command keeps its sender's.
void PlantAccount::NoteDriverOwner(std::uint64_t step, std::uint32_t strength,
                                   std::uint64_t origin) {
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
std::uint32_t PlantAccount::SourceIndex(std::uint64_t origin, msg::Role role) {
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

msg::PlantReport PlantAccount::Report(std::uint64_t step, const GateCounts& road,
                                      const GateCounts& driver) const {
  const PlantRun& run = settings_.run;
  msg::PlantReport r;
  r.header(
      msg::MakeHeader(settings_.options.run_id, step, settings_.exchange_step_ns, msg::kRolePlant));
  r.clock(settings_.options.realtime ? msg::kClockRealtime : msg::kClockLockstep);
  r.on_missing(run.policy.hold ? msg::kOnMissingHold : msg::kOnMissingStop);
  r.max_held_steps(run.policy.max_held_steps);
  r.road(ToAccount(road));
  r.driver(ToAccount(driver));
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

void PlantAccount::FillStatus(const GateCounts& road, const GateCounts& driver,
                              msg::ProcessStatus* s) const {
  s->deadline_misses(misses_);
  s->lateness_p50_us(lateness_.QuantileUs(0.5));
  s->lateness_p99_us(lateness_.QuantileUs(0.99));
  s->lateness_max_us(lateness_.MaxUs());
  s->held_steps(road.held + driver.held);
  s->bad_samples(road.BadTotal() + driver.BadTotal());
  s->events(event_count_);
  s->last_event(last_event_);
}

}  // namespace roadrig::plant_node
