#include "sim/replay.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "config/config_error.h"
#include "config/json_file.h"
#include "config/text_file.h"
#include "monitor/core/trace_format.h"
#include "monitor/recording/inputs_file.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace roadrig::sim {

using config::ConfigError;

plant::InputSample RecordedSource::Sample(long long k, double /*t_k*/,
                                          const plant::StateVector& /*latest*/) {
  // Replay checked that row k is step k for every k of the run.
  const monitor::InputsRow& r = rows_[static_cast<std::size_t>(k)];
  plant::InputSample s;
  s.delta_rad = r.delta_rad;
  s.u_m = r.u_m;
  s.ud_m_per_s = r.ud_m_per_s;
  return s;
}

ReplayResult Replay(const std::string& dir) {
  const std::string summary_path = dir + "/summary.json";
  const std::string inputs_path = dir + "/inputs.csv";
  const std::string trace_path = dir + "/trace.csv";
  const nlohmann::json summary = config::LoadJsonFile(summary_path);
  if (!summary.is_object() || !summary.contains("scenario") || !summary["scenario"].is_object()) {
    throw ConfigError(summary_path, "scenario", "missing: the resolved scenario of the run");
  }
  // The resolved scenario has its vehicle inlined; relative files (a path) resolve against DIR.
  const scenario::Scenario s = scenario::ResolveScenario(
      scenario::ScenarioYaml(summary["scenario"]), summary_path + ": scenario", dir);
  const std::string hash = scenario::Sha256Hex(scenario::CanonicalJson(s.resolved));
  const nlohmann::json hash_value = summary.value("parameter_hash_sha256", nlohmann::json());
  const std::string recorded_hash = hash_value.is_string() ? hash_value.get<std::string>() : "";
  if (hash != recorded_hash) {
    throw ConfigError(
        summary_path, "parameter_hash_sha256",
        "is '" + recorded_hash + "', but the scenario recorded beside it hashes to " + hash);
  }
  if (s.inputs == scenario::InputMode::kAnalytic && !s.closed_loop) {
    throw ConfigError(summary_path, "scenario.inputs",
                      "analytic: the plant saw no exchange samples, so there is nothing to replay");
  }
  config::CheckReadableFile(inputs_path, config::kRecordingFileLimit, "a recording");
  config::CheckReadableFile(trace_path, config::kRecordingFileLimit, "a recording");
  const std::vector<monitor::InputsRow> inputs = monitor::ReadInputs(inputs_path);
  const long long steps = s.exchange_steps();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i].step != i) {
      throw ConfigError(inputs_path + ":" + std::to_string(i + 2), "step",
                        std::to_string(inputs[i].step) + " where step " + std::to_string(i) +
                            " belongs (a sample missing, repeated or out of order)");
    }
    // Time comes from the step (as every writer computes it): a t that is not is not the run's.
    const double t = static_cast<double>(i) * s.exchange_step_s;
    if (inputs[i].t_s != t || std::signbit(inputs[i].t_s) != std::signbit(t)) {
      throw ConfigError(inputs_path + ":" + std::to_string(i + 2), "t",
                        "recorded " + monitor::FormatDouble(inputs[i].t_s) + ", but step " +
                            std::to_string(i) + " is at t = " + monitor::FormatDouble(t));
    }
  }
  if (static_cast<long long>(inputs.size()) != steps + 1) {
    throw ConfigError(inputs_path, "step",
                      std::to_string(inputs.size()) + " samples; the run has " +
                          std::to_string(steps + 1) + " (steps 0 to " + std::to_string(steps) +
                          ")");
  }
  std::ifstream recorded(trace_path);
  std::string line;
  if (!recorded || !std::getline(recorded, line)) throw ConfigError(trace_path, "", "cannot read");
  std::string header = monitor::TraceHeaderLine();
  header.pop_back();  // getline drops the '\n'
  if (line != header) {
    throw ConfigError(trace_path + ":1", "", "the header is not trace.csv's: '" + line + "'");
  }

  ReplayResult result;
  result.steps = steps;
  const long long per_row = plant::WholeSteps(s.output_interval_s, s.exchange_step_s);
  plant::SimulationOptions options;
  options.integrator = s.integrator;
  options.step_s = s.integration_step_s;
  options.output_interval_s = s.output_interval_s;
  options.keep_trace = false;
  long long row = 0;
  options.on_row = [&](const plant::StepSample& sample) {
    const long long this_row = row++;
    if (!result.difference.empty()) return;
    const monitor::TraceValues values = TraceRowValues(sample);
    const std::string where = "step " + std::to_string(this_row * per_row) +
                              " (t = " + monitor::FormatDouble(sample.t_s) + " s), ";
    if (!std::getline(recorded, line)) {
      result.difference =
          where + "the recorded trace ends before it (" + std::to_string(this_row) + " rows)";
      return;
    }
    const std::vector<std::string> cells = monitor::SplitCsvLine(line);
    for (std::size_t c = 0; c < values.size(); ++c) {
      const std::string replayed = monitor::FormatDouble(values[c]);
      const std::string got = c < cells.size() ? cells[c] : "(missing)";
      if (got != replayed) {
        result.difference = where + "column " + monitor::kTraceHeader[c] + ": recorded " + got +
                            ", replayed " + replayed;
        return;
      }
    }
    if (cells.size() != values.size()) {
      result.difference = where + "the recorded row has " + std::to_string(cells.size()) +
                          " columns, not " + std::to_string(values.size());
      return;
    }
    ++result.rows_compared;
  };
  RecordedSource source(inputs);
  plant::SimulationResult sim;
  try {
    sim = plant::SimulateSampled(scenario::MakeModel(s), source, s.duration_s, s.exchange_step_s,
                                 options);
  } catch (const plant::IntegratorError& e) {
    throw ConfigError(dir, "", std::string("the replay failed: ") + e.what());
  }
  if (!sim.ok) throw ConfigError(dir, "", "the replay failed: " + sim.error);
  if (result.difference.empty() && std::getline(recorded, line) && !line.empty()) {
    result.difference = "the recorded trace has rows after the last step of the run (" +
                        std::to_string(row) + " rows replayed)";
  }
  // What is certified is the files as they are: trace.csv's SHA-256 must be the one summary.json
  // recorded (a file changed after the run in a way the comparison cannot see is not the run's).
  if (result.difference.empty()) {
    const nlohmann::json sha_value = summary.value("trace_csv_sha256", nlohmann::json());
    const std::string recorded_sha = sha_value.is_string() ? sha_value.get<std::string>() : "";
    const std::string trace_sha = scenario::Sha256OfFile(trace_path);
    if (recorded_sha != trace_sha) {
      result.difference = "trace.csv as a whole: its SHA-256 is " + trace_sha +
                          ", summary.json's " +
                          (recorded_sha.empty() ? std::string("trace_csv_sha256 is missing")
                                                : "trace_csv_sha256 is " + recorded_sha) +
                          " (one of them was changed after the run)";
    }
  }
  // The metrics, over every integration step, as summary.json wrote them.
  if (result.difference.empty()) {
    const nlohmann::json metrics = summary.value("metrics", nlohmann::json::object());
    for (const auto& [name, value] : MetricRows(sim.metrics)) {
      // Bit for bit: summary.json's numbers read back as the doubles written (%.17g tells -0
      // from 0); a metric that is not finite is written as null.
      const std::string replayed = monitor::FormatDouble(value);
      const bool present = metrics.is_object() && metrics.contains(name);
      const nlohmann::json recorded_value = present ? metrics[name] : nlohmann::json();
      const std::string got = recorded_value.is_number()
                                  ? monitor::FormatDouble(recorded_value.get<double>())
                              : recorded_value.is_null() && present ? std::string("null")
                              : present                             ? recorded_value.dump()
                                                                    : std::string("(missing)");
      const bool same = got == replayed || (got == "null" && !std::isfinite(value));
      if (!same) {
        result.difference =
            "metric " + name + ": recorded " + got + ", replayed " + replayed + " (summary.json)";
        break;
      }
    }
  }
  result.identical = result.difference.empty();
  return result;
}

}  // namespace roadrig::sim
