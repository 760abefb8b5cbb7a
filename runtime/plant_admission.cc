#include "runtime/plant_admission.h"

#include <algorithm>
#include <cstring>
#include <set>

#include "runtime/control.h"

namespace roadrig::node {

namespace {

bool Contains(const std::vector<std::uint64_t>& v, std::uint64_t x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::size_t PlantAdmission::Admit() {
  admitted_.clear();
  bool road = false;
  // This launch's own processes first (so that a road started by hand on its run id is not
  // taken for its road), then those started by hand; none of another launch.
  for (const bool own : {true, false}) {
    for (const std::uint64_t instance : ready_order_) {
      const ControlSender& s = c_->joiners_.at(instance);
      const bool of_session = c_->session_ != 0 && s.session == c_->session_;
      if (own != (of_session || c_->session_ == 0)) continue;
      if (s.session != 0 && s.session != c_->session_) continue;  // another launch's
      if (s.role == msg::kRoleRoad) {
        if (road) continue;  // one road: a second is told on the start that it is not part of it
        road = true;
      }
      if (admitted_.size() < 16) admitted_.push_back(instance);
    }
  }
  return admitted_.size();
}

bool PlantAdmission::Admitted(std::uint64_t participant, msg::Role role) {
  const auto known = [&] {
    for (const auto& [instance, j] : c_->joiners_) {
      if (j.participant == participant && j.role == role &&
          (Contains(admitted_, instance) || Contains(late_, instance))) {
        return true;
      }
    }
    return false;
  };
  if (known()) return true;
  std::string ignored;
  c_->Pump(std::chrono::milliseconds(0), &ignored);
  return known();
}

bool PlantAdmission::Identify(std::uint64_t participant, msg::Role role,
                              msg::InputSource* out) const {
  *out = msg::InputSource();
  out->role(role);
  for (const auto& [instance, j] : c_->joiners_) {
    if (j.participant != participant || j.role != role) continue;
    out->name(j.name);
    out->vendor(j.vendor);
    out->version(j.version);
    out->inputs_source(j.inputs_source);
    out->instance(instance);
    return true;
  }
  return false;
}

bool PlantAdmission::HearOtherPlants(std::chrono::milliseconds timeout, std::string* error) {
  return c_->PumpUntil(
      [this] {
        int heard = 0;
        for (const auto& [instance, s] : c_->plants_) heard += s.pid != 0 ? 1 : 0;
        return heard >= c_->PlantsDiscovered();  // other plants of this run id
      },
      timeout, error);
}

bool PlantAdmission::HearDiscoveredDrivers(std::chrono::milliseconds timeout, std::string* error) {
  return c_->PumpUntil(
      [this] {
        std::set<std::uint64_t> heard;  // by participant: a driver's ready arrives again and again
        for (const auto& [instance, s] : c_->joiners_) {
          if (s.role == msg::kRoleDriver) heard.insert(s.participant);
        }
        return static_cast<int>(heard.size()) >= c_->Discovered(msg::kRoleDriver);
      },
      timeout, error);
}

bool PlantAdmission::TakesPart(const msg::RunControl& m, std::uint64_t sender) {
  if (Contains(admitted_, sender) || Contains(late_, sender)) return true;
  // A process that joins the run under way, of its scenario and clock: a driver (by ownership),
  // a monitor, a road in real time (one restarted). Any other is not of this run and is ignored
  // (it refuses itself on our start).
  const msg::Role from = m.header().source_id();
  const std::string their_hash(m.parameter_hash_sha256().data(),
                               strnlen(m.parameter_hash_sha256().data(), 65));
  const bool joins = their_hash == c_->hash_ && ClockOf(m) == c_->clock_ &&
                     m.command() == msg::kCommandReady &&
                     (from == msg::kRoleDriver || from == msg::kRoleMonitor ||
                      (from == msg::kRoleRoad && c_->clock_ == msg::kClockRealtime));
  if (joins) late_.push_back(sender);
  return joins;
}

bool PlantAdmission::OfThisRun(std::uint64_t sender) const {
  return admitted_.empty() || Contains(admitted_, sender);
}

bool PlantAdmission::FromOtherPlant(const msg::RunControl& m, std::uint64_t from,
                                    std::uint64_t participant, const ControlSender& s,
                                    std::string* error) {
  // Another plant on this run id. The run id is the one's that started first, else the one's
  // that began first; the other refuses itself (before its start, or as soon as it hears the
  // other after a start that raced: discovery on a busy machine has no bound), and never
  // touches the run that keeps it.
  c_->others_.insert(participant);
  if (m.command() >= msg::kCommandEnd) return true;
  const bool we_started = c_->last_[c_->role_] >= msg::kCommandStart;
  const bool they_started = m.command() >= msg::kCommandStart;
  if (we_started && !they_started) return true;  // it gives way on our start
  const bool earlier =
      s.since_ns < c_->since_ns_ || (s.since_ns == c_->since_ns_ && from < c_->instance_);
  const bool theirs = they_started && !we_started ? true : earlier;
  return theirs ? c_->Refuse(c_->InUse(s), error) : true;
}

}  // namespace roadrig::node
