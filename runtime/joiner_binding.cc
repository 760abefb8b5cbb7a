#include "runtime/joiner_binding.h"

#include <algorithm>
#include <cstring>

#include "runtime/control.h"

namespace roadrig::node {

namespace {

bool Contains(const std::vector<std::uint64_t>& v, std::uint64_t x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

void JoinerBinding::Apply(const NodeOptions& options) {
  late_ok_ = options.rejoin || c_->role_ == msg::kRoleDriver ||
             (c_->role_ == msg::kRoleMonitor && !options.monitor_required);
  may_rejoin_ = options.may_rejoin;
}

bool JoinerBinding::FromOurPlant(std::uint64_t participant) const {
  return plant_participant_ != 0 ? participant == plant_participant_
                                 : c_->others_.count(participant) == 0;
}

bool JoinerBinding::PlantUnheard(std::string* error) {
  if (!may_rejoin_ || !c_->process_->secured() || !c_->plants_.empty()) {
    return false;
  }
  const runtime::TimePoint now = c_->process_->clock().Now();
  if (c_->PlantsDiscovered() == 0) {
    plant_discovered_at_.reset();
    return false;
  }
  if (!plant_discovered_at_) plant_discovered_at_ = now;
  if (now - *plant_discovered_at_ < kUnheardPlantRejoin) return false;
  rejoin_ = true;
  *error = "the plant of run " + c_->run_id_ + " was discovered " +
           std::to_string(kUnheardPlantRejoin.count()) +
           " s ago but not one of its messages arrived; with DDS Security, most likely the "
           "authentication handshake between the two participants stalled (Fast DDS 2.9; "
           "docs/security.md, \"Known limits\")";
  return true;
}

bool JoinerBinding::FromPlant(const msg::RunControl& m, std::uint64_t from,
                              std::uint64_t participant, ControlSender* s, std::string* error) {
  if (bound_ == 0 && c_->session_ != 0 && s->session != c_->session_) {
    c_->others_.insert(participant);  // another launch's plant
  }
  if (bound_ != 0 && from != bound_) c_->others_.insert(participant);
  if (bound_ == 0) {
    if (c_->session_ != 0 && s->session != c_->session_) {
      // Another launch's plant. Once it started, it holds the run id: this launch's plant gives
      // way to it (perhaps before this process heard it at all).
      return m.command() == msg::kCommandStart ? c_->Refuse(c_->InUse(*s), error) : true;
    }
    if (m.command() == msg::kCommandAbort) return true;
    if (m.command() >= msg::kCommandStart && !Contains(s->admitted, c_->instance_) && !late_ok_) {
      return c_->Refuse(
          c_->InUse(*s) + " (it started the run without this process" +
              (c_->role_ == msg::kRoleMonitor ? "" : "; --rejoin joins a run under way") + ")",
          error);
    }
    bound_ = from;  // this process's plant from now on
    plant_participant_ = participant;
    for (const auto& [instance, o] : c_->plants_) {
      if (instance != from && o.participant != 0) c_->others_.insert(o.participant);
    }
  }
  if (from != bound_) return true;  // another plant on this run id: not ours
  c_->reads_of_[from] = m.reads();
  c_->role_of_[from] = msg::kRolePlant;
  if (m.command() == msg::kCommandStart && c_->last_[msg::kRolePlant] < msg::kCommandStart &&
      !Contains(s->admitted, c_->instance_) && !late_ok_) {
    return c_->Refuse(c_->InUse(*s) + " (its plant admitted another " + msg::RoleName(c_->role_) +
                          " and started without this one)",
                      error);
  }
  const std::string hash(m.parameter_hash_sha256().data(),
                         strnlen(m.parameter_hash_sha256().data(), 65));
  const msg::Clock their_clock = ClockOf(m);
  if (hash != c_->hash_ || their_clock != c_->clock_) {
    // The plant judges (it sees every peer's ready) and aborts, which then names both here.
    c_->mismatch_ =
        hash != c_->hash_
            ? "the plant runs another scenario: its parameter hash " + hash + ", ours " + c_->hash_
            : std::string("the plant runs with --clock ") + ClockName(their_clock) +
                  ", this process with --clock " + ClockName(c_->clock_);
  }
  if (m.command() == msg::kCommandAbort) {
    // A plant that gave way to another one on this run id: say which holds it (its messages
    // may still be on their way, on a busy machine too: up to 2 s to hear them, while another
    // plant of this run id is discovered).
    // After the start: one that started before ours (ours gave way to it, FromPlant).
    const bool before_start = c_->last_[msg::kRolePlant] < msg::kCommandStart;
    const auto holder = [&]() -> const ControlSender* {
      for (const auto& [instance, o] : c_->plants_) {
        if (instance == from || o.command >= msg::kCommandEnd || o.pid == 0) continue;
        if (before_start || (o.command >= msg::kCommandStart && o.since_ns <= s->since_ns))
          return &o;
      }
      return nullptr;
    };
    const auto deadline = c_->process_->clock().Now() + std::chrono::seconds(2);
    msg::RunControl other;
    runtime::SampleInfo info;
    while (holder() == nullptr && c_->process_->clock().Now() < deadline &&
           c_->PlantsDiscovered() >= (before_start ? 1 : 2)) {
      if (!c_->reader_->Take(&other, std::chrono::milliseconds(50), &info)) continue;
      if (!c_->Readable(other, info.participant)) continue;
      if (other.header().source_id() != msg::kRolePlant || other.instance() == from) continue;
      ControlSender& o = c_->plants_[other.instance()];
      o.participant = info.participant;
      c_->others_.insert(o.participant);
      o.command = std::max(o.command, other.command());
      o.host.assign(other.host().data(), strnlen(other.host().data(), other.host().size()));
      o.pid = other.pid();
      o.since_ns = other.since_ns();
    }
    if (const ControlSender* o = holder())
      return c_->Refuse(c_->InUse(*o) + " (this run's plant gave way to it)", error);
    *error = c_->mismatch_.empty() ? std::string("the plant aborted the run") : c_->mismatch_;
    return false;
  }
  msg::Command& last = c_->last_[msg::kRolePlant];
  last = std::max(last, m.command());
  return true;
}

bool JoinerBinding::OfItsRun(std::uint64_t sender, msg::Role from, std::uint64_t participant) {
  // The readers a producer awaits: of this run (its plant's admitted, once it started).
  const auto plant = c_->plants_.find(bound_);
  if (plant != c_->plants_.end() && plant->second.command >= msg::kCommandStart &&
      !Contains(plant->second.admitted, sender)) {
    // Not of this run (a driver may join late: ownership decides among drivers).
    if (from != msg::kRoleDriver) c_->others_.insert(participant);
    return false;
  }
  return true;
}

bool JoinerBinding::OfThisRun(std::uint64_t sender) const {
  if (sender == bound_) return true;
  const auto plant = c_->plants_.find(bound_);
  return plant == c_->plants_.end() || plant->second.command < msg::kCommandStart ||
         Contains(plant->second.admitted, sender);
}

}  // namespace roadrig::node
