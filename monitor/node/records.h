#pragma once
// The monitor's JSON records (docs/monitor.md): the process statuses (status.json), the
// failure of a run (failure.json), the recording section and the plant's account (the
// "recording" and "plant" of summary.json). Pure functions of what the monitor heard; objects
// keep their keys in the order written. Wall-clock figures (latencies, compute times,
// microseconds) are rounded to the nanosecond they were measured in; they are not part of the
// deterministic results.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "idl/roadrig.h"
#include "monitor/core/step_stream.h"
#include "runtime/histogram.h"

namespace roadrig::monitor_node {

/// A switch of the driver topic's owner (exclusive ownership): from this step on, the plant
/// integrated the commands of the writer of this strength (a person taking over from the
/// scripted driver, and handing back). From the plant's report, so that it is what inputs.csv
/// shows, not when the monitor first heard a writer.
struct OwnerChange {
  std::uint64_t step;
  std::uint32_t strength;
  std::uint32_t source = 0;  ///< an index into RecordingInfo::sources
};

/// A process whose samples the plant integrated, as its ready said (msg::InputSource).
struct SourceInfo {
  std::string name, vendor, version;
  msg::Role role = msg::kRoleNone;
  bool scenario = false;  ///< its samples are its scenario's own (msg::kSourceScenario)
};

/// What arrived on one recorded topic. Views: the stream and histogram must outlive the record.
struct TopicRecord {
  const char* name = "";
  const monitor::StepStream* stream = nullptr;
  const node::DurationHistogram* latency = nullptr;  ///< publish to receive, wall clock
  std::uint64_t beyond = 0;  ///< samples of steps after the run's last (not of this run)
};

/// The recording of a run: where the monitor joined, its files, and per topic what arrived.
struct RecordingInfo {
  bool complete = false;  ///< the state topic: every step once and in order
  /// The road and driver topics, from the plant's account (InputTopicsComplete).
  bool input_topics_complete = false;
  std::uint64_t joined_at_step = 0;
  std::string trace_file;           ///< as named in the run's folder; empty when none was written
  std::string inputs_file;          ///< likewise
  std::vector<TopicRecord> topics;  ///< the topics this monitor reads (the state)
  std::vector<OwnerChange> driver_owners;  ///< the first of them (the report holds 32)
  std::uint64_t driver_owner_changes = 0;  ///< all of them
  std::vector<SourceInfo> sources;         ///< of the plant's report
  std::uint64_t last_step = 0;             ///< N: the last stretch ends there
};

/// Why the plant's report cannot be written, naming the field that holds no value of its enum
/// ("PlantReport.event[2].role 9 is not a role"); empty when it can. The plant may be another
/// program's: an IDL enum field takes whatever 32 bits arrived.
std::string InvalidReport(const msg::PlantReport& report);
/// Likewise for a process's status: its header.source_id must be a role (status.json keys the
/// processes by it).
std::string InvalidStatus(const msg::ProcessStatus& status);

/// Whether the plant integrated, at every step, its own sample of the road and of the driver:
/// none held (missing, late or refused), none refused (its account, `report`).
bool InputTopicsComplete(const msg::PlantReport& report);

/// The stretches of the driver's owner in the plant's report.
std::vector<OwnerChange> DriverOwnersOf(const msg::PlantReport& report);
/// The processes whose samples the plant integrated, from its report.
std::vector<SourceInfo> SourcesOf(const msg::PlantReport& report);

/// A wall-clock figure in microseconds as written: rounded to 3 decimals (the nanosecond), the
/// double that "%.3f" reads back as.
double RoundedMicroseconds(double us);

/// The name of a run event kind of the plant's report ("peer_vanished", ...; "unknown").
const char* EventName(msg::EventKind kind);

/// p50, p99 and max of a duration (microseconds) and its histogram in the report's bins
/// (node::kReportBinEdgesUs), keyed by node::ReportBinLabel: "<1", "<2", "<5", ... "<1000000",
/// ">=1000000".
nlohmann::ordered_json QuantilesJson(double p50_us, double p99_us, double max_us,
                                     const std::array<std::uint64_t, node::kReportBins>& bins);

/// The plant's account of one input topic: late, held, refused by kind, ...
nlohmann::ordered_json InputJson(const msg::InputAccount& account);

/// The plant's account of its clock and inputs (summary.json "plant", failure.json "plant").
nlohmann::ordered_json PlantAccountJson(const msg::PlantReport& report);

/// One recorded topic: samples, gaps, missing steps, duplicates, reorderings, latency and the
/// first problems as text.
nlohmann::ordered_json TopicJson(const TopicRecord& topic);

/// The stretches of the driver topic's owner: from and to step, strength, and who steered.
nlohmann::ordered_json OwnersJson(const RecordingInfo& recording);

/// The recording section of summary.json.
nlohmann::ordered_json RecordingJson(const RecordingInfo& recording);

/// status.json: every process's last status, keyed by role name, in the order of the roles.
nlohmann::ordered_json StatusesJson(const std::map<msg::Role, msg::ProcessStatus>& heard);

/// failure.json: the error, the plant's account when it sent one (null otherwise) and the trace
/// file written up to the failure (empty when none).
nlohmann::ordered_json FailureJson(const std::string& error, const msg::PlantReport* report,
                                   const std::string& trace_file);

/// The text of a JSON file: 2-space indent and a final newline; invalid UTF-8 in strings is
/// replaced by U+FFFD, so the text is always valid JSON.
std::string JsonText(const nlohmann::ordered_json& value);

/// Writes JsonText(value) to `path`, whole or not at all (config::WriteWholeFile); false with
/// `error` naming the file and why.
bool WriteJsonFile(const std::string& path, const nlohmann::ordered_json& value,
                   std::string* error);

}  // namespace roadrig::monitor_node
