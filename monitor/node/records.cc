#include "monitor/node/records.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "config/whole_file.h"
#include "runtime/header.h"
#include "runtime/node_common.h"
#include "runtime/refused_kinds.h"
#include "runtime/status.h"

namespace roadrig::monitor_node {

double RoundedMicroseconds(double us) {
  // Beyond 1e15 us (not finite, or 30 years) a double has no 3 decimals to round.
  if (!(std::abs(us) < 1e15)) return us;
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", us);
  return std::strtod(text, nullptr);
}

const char* EventName(msg::EventKind kind) {
  switch (kind) {
    case msg::kEventPeerVanished:
      return "peer_vanished";
    case msg::kEventPeerRejoined:
      return "peer_rejoined";
    case msg::kEventPolicyStop:
      return "policy_stop";
    case msg::kEventHoldBegan:
      return "hold_began";
    default:
      return "unknown";
  }
}

nlohmann::ordered_json QuantilesJson(double p50_us, double p99_us, double max_us,
                                     const std::array<std::uint64_t, node::kReportBins>& bins) {
  nlohmann::ordered_json out;
  out["p50"] = RoundedMicroseconds(p50_us);
  out["p99"] = RoundedMicroseconds(p99_us);
  out["max"] = RoundedMicroseconds(max_us);
  nlohmann::ordered_json& histogram = out["histogram"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < bins.size(); ++i) histogram[node::ReportBinLabel(i)] = bins[i];
  return out;
}

nlohmann::ordered_json InputJson(const msg::InputAccount& a) {
  nlohmann::ordered_json out;
  out["late"] = a.late();
  out["held"] = a.held();
  out["max_hold_steps"] = a.max_hold();
  out["late_arrivals"] = a.late_arrivals();
  out["duplicates"] = a.duplicates();
  out["conflicts"] = a.conflicts();
  // first_held is the step plus one, 0 for none
  out["first_held_step"] = a.first_held() == 0 ? nlohmann::ordered_json(nullptr)
                                               : nlohmann::ordered_json(a.first_held() - 1);
  nlohmann::ordered_json& refused = out["refused"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < node::kBadKinds; ++i) {
    refused[node::BadKindName(static_cast<std::uint32_t>(i))] = a.bad()[i];
  }
  return out;
}

namespace {
std::string Number(std::uint32_t value) { return std::to_string(value); }
}  // namespace

std::string InvalidReport(const msg::PlantReport& r) {
  if (r.clock() > msg::kClockRealtime) {
    return "PlantReport.clock " + Number(r.clock()) + " is not a clock";
  }
  if (r.on_missing() != msg::kOnMissingHold && r.on_missing() != msg::kOnMissingStop) {
    return "PlantReport.on_missing " + Number(r.on_missing()) + " is not an input policy";
  }
  // Those written: the events and sources the report holds.
  const std::size_t events = std::min<std::size_t>(r.events(), r.event().size());
  for (std::size_t i = 0; i < events; ++i) {
    const msg::RunEvent& e = r.event()[i];
    const std::string field = "PlantReport.event[" + std::to_string(i) + "]";
    if (e.kind() < msg::kEventPeerVanished || e.kind() > msg::kEventHoldBegan) {
      return field + ".kind " + Number(e.kind()) + " is not a run event";
    }
    if (e.role() != msg::kRoleNone && !msg::IsRole(e.role())) {
      return field + ".role " + Number(e.role()) + " is not a role";
    }
  }
  const std::size_t sources = std::min<std::size_t>(r.source_count(), r.sources().size());
  for (std::size_t i = 0; i < sources; ++i) {
    const msg::InputSource& s = r.sources()[i];
    const std::string field = "PlantReport.sources[" + std::to_string(i) + "]";
    if (!msg::IsRole(s.role())) return field + ".role " + Number(s.role()) + " is not a role";
    if (s.inputs_source() > msg::kSourceExternal) {
      return field + ".inputs_source " + Number(s.inputs_source()) + " is not a source";
    }
  }
  return "";
}

std::string InvalidStatus(const msg::ProcessStatus& s) {
  if (msg::IsRole(s.header().source_id())) return "";
  return "ProcessStatus.header.source_id " + Number(s.header().source_id()) + " is not a role";
}

bool InputTopicsComplete(const msg::PlantReport& report) {
  for (const msg::InputAccount* a : {&report.road(), &report.driver()}) {
    if (a->held() != 0) return false;
    for (std::size_t i = 0; i < node::kBadKinds; ++i) {
      if (a->bad()[i] != 0) return false;
    }
  }
  return true;
}

nlohmann::ordered_json PlantAccountJson(const msg::PlantReport& r) {
  nlohmann::ordered_json out;
  out["clock"] = node::ClockName(r.clock());
  out["input_policy"] = {{"on_missing", r.on_missing() == msg::kOnMissingHold ? "hold" : "stop"},
                         {"max_held_steps", r.max_held_steps()}};
  out["inputs"] = {{"road", InputJson(r.road())}, {"driver", InputJson(r.driver())}};
  out["steps"] = r.steps();
  out["deadline_misses"] = r.deadline_misses();
  out["lateness_us"] = QuantilesJson(r.lateness_p50_us(), r.lateness_p99_us(), r.lateness_max_us(),
                                     r.lateness_bins());
  out["step_compute_us"] =
      QuantilesJson(r.compute_p50_us(), r.compute_p99_us(), r.compute_max_us(), r.compute_bins());
  out["hold_starts"] = r.hold_starts();
  out["events_total"] = r.events();
  nlohmann::ordered_json& events = out["events"] = nlohmann::ordered_json::array();
  // The report holds the first few events of the run; after_s is wall clock from the first.
  const std::size_t shown = std::min<std::size_t>(r.events(), r.event().size());
  for (std::size_t i = 0; i < shown; ++i) {
    const msg::RunEvent& e = r.event()[i];
    nlohmann::ordered_json event;
    event["step"] = e.step();
    event["kind"] = EventName(e.kind());
    event["peer"] = e.role() == msg::kRoleNone ? "" : msg::RoleName(e.role());
    event["after_s"] = static_cast<double>(e.wall_ns() - r.event()[0].wall_ns()) * 1e-9;
    events.push_back(std::move(event));
  }
  return out;
}

nlohmann::ordered_json TopicJson(const TopicRecord& t) {
  const monitor::StepStream& s = *t.stream;
  nlohmann::ordered_json out;
  out["samples"] = s.samples();
  out["gaps"] = s.gaps();
  out["missing_steps"] = s.missing();
  out["duplicates"] = s.duplicates();
  out["out_of_order"] = s.out_of_order();
  out["latency_us"] = {{"p50", RoundedMicroseconds(t.latency->QuantileUs(0.5))},
                       {"p99", RoundedMicroseconds(t.latency->QuantileUs(0.99))},
                       {"max", RoundedMicroseconds(t.latency->MaxUs())}};
  nlohmann::ordered_json& problems = out["problems"] = s.notes();
  if (t.beyond > 0) {
    problems.push_back(std::to_string(t.beyond) + " samples of steps after the run's last");
  }
  return out;
}

std::vector<OwnerChange> DriverOwnersOf(const msg::PlantReport& report) {
  std::vector<OwnerChange> owners;
  const std::size_t n =
      std::min<std::size_t>(report.driver_owner_changes(), report.driver_owners().size());
  for (std::size_t i = 0; i < n; ++i) {
    const msg::DriverOwner& o = report.driver_owners()[i];
    owners.push_back({o.from_step(), o.strength(), o.source()});
  }
  return owners;
}

namespace {
std::string Text(const std::array<char, 32>& text) {
  return std::string(text.data(), strnlen(text.data(), text.size()));
}

nlohmann::ordered_json SourceJson(const SourceInfo& s) {
  return {{"name", s.name},
          {"vendor", s.vendor},
          {"version", s.version},
          {"source", s.scenario ? "scenario" : "external"}};
}

// "scenario" when every process of `role` whose samples were integrated said they are its
// scenario's own, "external" when none did, "mixed" otherwise (and "none" without any).
std::string SourceOfRole(const std::vector<SourceInfo>& sources, msg::Role role,
                         const std::vector<std::uint32_t>& used) {
  bool scenario = false, external = false;
  for (const std::uint32_t i : used) {
    if (i >= sources.size() || sources[i].role != role) continue;
    (sources[i].scenario ? scenario : external) = true;
  }
  return scenario && external ? "mixed" : scenario ? "scenario" : external ? "external" : "none";
}
}  // namespace

std::vector<SourceInfo> SourcesOf(const msg::PlantReport& report) {
  std::vector<SourceInfo> out;
  const std::size_t n = std::min<std::size_t>(report.source_count(), report.sources().size());
  for (std::size_t i = 0; i < n; ++i) {
    const msg::InputSource& s = report.sources()[i];
    out.push_back({Text(s.name()), Text(s.vendor()), Text(s.version()), s.role(),
                   s.inputs_source() == msg::kSourceScenario});
  }
  return out;
}

nlohmann::ordered_json OwnersJson(const RecordingInfo& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  const bool cut = r.driver_owner_changes > r.driver_owners.size();
  for (std::size_t i = 0; i < r.driver_owners.size(); ++i) {
    const OwnerChange& o = r.driver_owners[i];
    nlohmann::ordered_json stretch;
    stretch["from_step"] = o.step;
    // To the step before the next stretch, or N; unknown past the report's list.
    if (i + 1 < r.driver_owners.size()) {
      stretch["to_step"] = r.driver_owners[i + 1].step - (r.driver_owners[i + 1].step > 0 ? 1 : 0);
    } else {
      stretch["to_step"] =
          cut ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.last_step);
    }
    stretch["strength"] = o.strength;
    stretch["driver"] = o.source < r.sources.size() ? SourceJson(r.sources[o.source])
                                                    : nlohmann::ordered_json(nullptr);
    out.push_back(std::move(stretch));
  }
  return out;
}

nlohmann::ordered_json RecordingJson(const RecordingInfo& r) {
  nlohmann::ordered_json out;
  out["complete"] = r.complete;
  out["input_topics_complete"] = r.input_topics_complete;
  out["joined_at_step"] = r.joined_at_step;
  out["trace_file"] = r.trace_file;
  out["inputs_file"] = r.inputs_file;
  nlohmann::ordered_json& topics = out["topics"] = nlohmann::ordered_json::object();
  for (const TopicRecord& t : r.topics) topics[t.name] = TopicJson(t);
  out["driver_owners"] = OwnersJson(r);
  if (r.driver_owner_changes > r.driver_owners.size()) {
    out["driver_owner_changes"] = r.driver_owner_changes;  // the list holds the first of them
  }
  // Who gave the inputs: the scenario's own processes, or others (another program, a person).
  std::vector<std::uint32_t> drivers, roads;
  nlohmann::ordered_json& road = out["road"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.sources.size(); ++i) {
    if (r.sources[i].role == msg::kRoleRoad) {
      roads.push_back(static_cast<std::uint32_t>(i));
      road.push_back(SourceJson(r.sources[i]));
    }
  }
  for (const OwnerChange& o : r.driver_owners) drivers.push_back(o.source);
  out["steering_source"] = SourceOfRole(r.sources, msg::kRoleDriver, drivers);
  out["road_source"] = SourceOfRole(r.sources, msg::kRoleRoad, roads);
  return out;
}

nlohmann::ordered_json StatusesJson(const std::map<msg::Role, msg::ProcessStatus>& heard) {
  nlohmann::ordered_json processes = nlohmann::ordered_json::object();
  for (const auto& [role, s] : heard) {
    nlohmann::ordered_json p;
    p["state"] = node::StatusStateName(s.state());
    p["steps_done"] = s.steps_done();
    p["step_compute_us"] = {{"p50", RoundedMicroseconds(s.step_compute_p50_us())},
                            {"p99", RoundedMicroseconds(s.step_compute_p99_us())},
                            {"max", RoundedMicroseconds(s.step_compute_max_us())}};
    p["late_samples"] = s.late_samples();
    p["deadline_misses"] = s.deadline_misses();
    p["lateness_us"] = {{"p50", RoundedMicroseconds(s.lateness_p50_us())},
                        {"p99", RoundedMicroseconds(s.lateness_p99_us())},
                        {"max", RoundedMicroseconds(s.lateness_max_us())}};
    p["held_steps"] = s.held_steps();
    p["refused_samples"] = s.bad_samples();
    p["events"] = s.events();
    processes[msg::RoleName(role)] = std::move(p);
  }
  nlohmann::ordered_json out;
  out["processes"] = std::move(processes);
  return out;
}

nlohmann::ordered_json FailureJson(const std::string& error, const msg::PlantReport* report,
                                   const std::string& trace_file) {
  nlohmann::ordered_json out;
  out["error"] = error;
  out["plant"] = report == nullptr ? nlohmann::ordered_json(nullptr) : PlantAccountJson(*report);
  out["trace_file"] = trace_file;
  return out;
}

std::string JsonText(const nlohmann::ordered_json& value) {
  return value.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

bool WriteJsonFile(const std::string& path, const nlohmann::ordered_json& value,
                   std::string* error) {
  return config::WriteWholeFile(path, JsonText(value), error);
}

}  // namespace roadrig::monitor_node
