#pragma once
// Pass/fail runs (docs/ci.md): the `expect:` block of a scenario, and its judgement of a
// recording. Kept out of the parameter hash: tightening a bound does not make another run.
//
//   expect:
//     max_ay_m_per_s2: {max: 6}        any metric of summary.json, {min: A}, {max: B} or both
//     lane_kept: true                  the closed-loop ISO 3888-1 track's gates (every trace row)
//     recording_complete: true         every step recorded, trace.csv whole (its SHA-256)
//     deadline_misses: {max: 0}        the plant's account (none in process)
//     held_steps: {max: 0}             steps the plant held an input, over its input topics
//
// Pure: the caller reads the files (cli/check_command.cc).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace roadrig::scenario {

/// A closed interval, either end open.
struct Bound {
  std::optional<double> min;
  std::optional<double> max;
};

/// The expectations of one run, in the order of their names (as JSON sorts them).
struct Expectation {
  std::string name;  ///< the key: a metric, lane_kept, recording_complete, deadline_misses, ...
  Bound bound;       ///< for a number
  std::optional<bool> flag;  ///< for lane_kept and recording_complete
};
struct Expectations {
  std::vector<Expectation> items;
  nlohmann::ordered_json written;  ///< the block, keys sorted, for summary.json ("expect")
  bool empty() const { return items.empty(); }
};

/// The metrics of summary.json an expectation may bound (sim::MetricRows's names).
const std::vector<std::string>& ExpectableMetrics();

/// What a recording shows, for Judge: its summary.json and what the files say beside it.
struct RecordingFacts {
  nlohmann::json summary;
  /// SHA-256 of trace.csv as found (empty: no trace.csv).
  std::string trace_sha256;
  /// The largest reach outside the track's gates over the trace's rows [m] (negative: the least
  /// margin inside); empty when the scenario has no track.
  std::optional<double> worst_gate_m;
};

/// One expectation judged.
struct Outcome {
  std::string name;
  bool passed = false;
  std::string value;     ///< what the recording shows ("5.3245978791010590", "true")
  std::string expected;  ///< what was asked ("at most 6", "true")
};

/// Judges every expectation of `e` on `facts`, in order.
std::vector<Outcome> Judge(const Expectations& e, const RecordingFacts& facts);

/// Parses an expectations mapping as written (the `expect` of a scenario, or `--expect FILE`),
/// from its JSON form (ScenarioJson). `has_track`: the scenario has the built-in ISO 3888-1
/// track (lane_kept needs it). Empty with `key` (under the block: "max_ay_m_per_s2.max") and
/// `reason` of the first error.
std::optional<Expectations> ParseExpectations(const nlohmann::ordered_json& block, bool has_track,
                                              std::string* key, std::string* reason);

/// JUnit XML of `outcomes`: one test suite `suite`, one test case per expectation (a failure
/// naming its value and what was expected).
std::string JunitXml(const std::string& suite, const std::vector<Outcome>& outcomes);

}  // namespace roadrig::scenario
