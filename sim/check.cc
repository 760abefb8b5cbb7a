#include "sim/check.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <system_error>

#include "config/config_error.h"
#include "config/json_file.h"
#include "config/text_file.h"
#include "config/yaml_file.h"
#include "driver/core/path_follower.h"
#include "monitor/core/csv_format.h"
#include "monitor/core/trace_format.h"
#include "scenario/scenario.h"

namespace roadrig::sim {

using config::ConfigError;

namespace {

bool Needs(const scenario::Expectations& e, const char* name) {
  return std::any_of(e.items.begin(), e.items.end(),
                     [name](const scenario::Expectation& x) { return x.name == name; });
}

// The worst reach outside the track's gates over the rows of `trace_path` (the footprint of
// the closed-loop driver's check: the axle distances ahead and behind, half the vehicle's
// width to each side).
double WorstGate(const scenario::Scenario& s, const std::string& trace_path) {
  config::CheckReadableFile(trace_path, config::kRecordingFileLimit, "a recording");
  std::ifstream in(trace_path);
  std::string line;
  if (!in || !std::getline(in, line)) throw ConfigError(trace_path, "", "cannot read");
  std::string header = monitor::TraceHeaderLine();
  header.pop_back();
  if (line != header) {
    throw ConfigError(trace_path + ":1", "", "the header is not trace.csv's: '" + line + "'");
  }
  const auto column = [](const char* name) {
    const auto& h = monitor::kTraceHeader;
    return static_cast<std::size_t>(std::find(std::begin(h), std::end(h), std::string(name)) -
                                    std::begin(h));
  };
  const std::size_t cx = column("X"), cy = column("Y"), cpsi = column("psi");
  const driver::Footprint footprint{s.vehicle.lf_m, s.vehicle.lr_m,
                                    s.closed_loop->vehicle_width_m / 2.0};
  double worst = -std::numeric_limits<double>::infinity();
  long long n = 1;
  long long rows = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> cells = monitor::SplitCsvLine(line);
    double x = 0.0, y = 0.0, psi = 0.0;
    std::string why;
    for (const auto& [c, v] : {std::pair{cx, &x}, std::pair{cy, &y}, std::pair{cpsi, &psi}}) {
      if (c >= cells.size() || !monitor::ParseCsvNumber(cells[c], v, &why)) {
        throw ConfigError(trace_path + ":" + std::to_string(n), monitor::kTraceHeader[c],
                          c >= cells.size() ? "missing" : why);
      }
    }
    worst = std::max(worst, driver::GateViolation(*s.closed_loop->track, footprint, x, y, psi));
    ++rows;
  }
  if (rows == 0) throw ConfigError(trace_path, "", "no rows: nothing to judge the lanes on");
  return worst;
}

// The expectations of `expect_file` (a mapping of them, or a scenario with an expect block).
scenario::Expectations LoadExpectFile(const std::string& expect_file, bool has_track) {
  const YAML::Node root = config::LoadYamlFile(expect_file);
  const bool in_scenario = root.IsMap() && root["expect"];
  if (!in_scenario && root.IsMap() && root["vehicle"]) {
    throw ConfigError(expect_file, "expect", "missing: a scenario without an expect block");
  }
  const nlohmann::ordered_json block = scenario::ScenarioJson(in_scenario ? root["expect"] : root);
  std::string key, reason;
  const auto e = scenario::ParseExpectations(block, has_track, &key, &reason);
  if (!e) throw ConfigError(expect_file + (in_scenario ? ": expect" : ""), key, reason);
  return *e;
}

}  // namespace

void CheckOutputPaths(const std::string& out, const std::string& junit) {
  namespace fs = std::filesystem;
  std::error_code e;
  if (fs::exists(out, e) && !fs::is_directory(out, e)) {
    throw ConfigError("--out " + out, "", "is a file, not a folder");
  }
  if (junit.empty()) return;
  // Both as the file system resolves them (links, "..": one file, two names), or as written.
  const auto resolved = [](const std::string& path) {
    std::error_code failed;
    const fs::path p = fs::weakly_canonical(fs::absolute(path), failed);
    return failed ? fs::absolute(path).lexically_normal() : p;
  };
  const fs::path folder = resolved(out);
  const fs::path file = resolved(junit);
  const std::string name = file.filename().string();
  const bool in_folder = file.parent_path() == folder;
  const bool own = in_folder && (name == "trace.csv" || name == "inputs.csv" ||
                                 name == "summary.json" || name == "status.json" ||
                                 name == "failure.json" || name.rfind("trace.from", 0) == 0 ||
                                 name.rfind("inputs.from", 0) == 0 || name == "logs");
  const bool in_logs = file.parent_path() == folder / "logs";
  if (own || in_logs || file == folder) {
    throw ConfigError("--junit " + junit, "",
                      "is the run's own file (in " + out +
                          "): give the JUnit file a name of its "
                          "own");
  }
  if (fs::is_directory(file, e)) throw ConfigError("--junit " + junit, "", "is a folder");
  // Writable before the run, not found out after it: its folder (the run's own is made by it).
  const fs::path parent = file.parent_path();
  if (!in_folder && !fs::is_directory(parent, e)) {
    throw ConfigError("--junit " + junit, "", "its folder " + parent.string() + " is not there");
  }
  if (in_folder && !fs::exists(parent, e)) return;  // made by the run, and written by it
  // A file made and removed beside it: what write permission alone does not tell (root, a
  // read-only or special file system).
  const std::string probe = (parent / (".junit-probe-" + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw ConfigError("--junit " + junit, "",
                      "cannot be written: " + std::string(std::strerror(errno)));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void CheckExpectOptions(const scenario::Scenario& s, const std::string& expect_file,
                        const std::string& junit) {
  if (!expect_file.empty()) {
    LoadExpectFile(expect_file, s.closed_loop && s.closed_loop->track);
  } else if (!junit.empty() && s.expect.empty()) {
    throw ConfigError("--junit " + junit, "",
                      "nothing to judge: " + s.file +
                          " has no expect block and no --expect FILE is given (docs/ci.md)");
  }
}

CheckResult CheckRecording(const std::string& dir, const std::string& expect_file) {
  const std::string summary_path = dir + "/summary.json";
  const nlohmann::json summary = config::LoadJsonFile(summary_path);
  if (!summary.is_object() || !summary.contains("scenario") || !summary["scenario"].is_object()) {
    throw ConfigError(summary_path, "scenario", "missing: the resolved scenario of the run");
  }
  const scenario::Scenario s = scenario::ResolveScenario(
      scenario::ScenarioYaml(summary["scenario"]), summary_path + ": scenario", dir);
  const bool has_track = s.closed_loop && s.closed_loop->track;
  std::optional<scenario::Expectations> e;
  if (!expect_file.empty()) {
    e = LoadExpectFile(expect_file, has_track);
  } else {
    if (!summary.contains("expect")) {
      throw ConfigError(summary_path, "expect",
                        "missing: the run's scenario has no expect block; give one with --expect "
                        "FILE (docs/ci.md)");
    }
    std::string key, reason;
    e = scenario::ParseExpectations(summary["expect"], has_track, &key, &reason);
    if (!e) throw ConfigError(summary_path + ": expect", key, reason);
  }
  // The trace the recording names (a monitor that joined late writes trace.fromK.csv).
  std::string trace = "trace.csv";
  if (summary.contains("recording") && summary["recording"].is_object()) {
    const std::string named = summary["recording"].value("trace_file", std::string());
    if (!named.empty() && named.find('/') == std::string::npos) trace = named;
  }
  scenario::RecordingFacts facts;
  facts.summary = summary;
  if (Needs(*e, "recording_complete"))
    facts.trace_sha256 = scenario::Sha256OfFile(dir + "/" + trace);
  if (has_track && Needs(*e, "lane_kept")) facts.worst_gate_m = WorstGate(s, dir + "/" + trace);
  CheckResult result;
  result.suite = "roadrig." + s.name;
  result.outcomes = scenario::Judge(*e, facts);
  return result;
}

}  // namespace roadrig::sim
