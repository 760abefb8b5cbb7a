// `roadrig plot DIR [--out PLOTDIR]`: the figures of a run's trace.csv (PNG and SVG, gnuplot).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "config/config_error.h"
#include "config/json_file.h"
#include "monitor/core/csv_format.h"
#include "report/gnuplot.h"
#include "report/trace_plot.h"
#include "runtime/log.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace roadrig::cli {

namespace {

namespace fs = std::filesystem;

struct PlotArgs {
  std::string dir;
  std::string out;
  std::string scenario;
};

int BadInput(const std::string& message) {
  log::Error("{}", message);
  return kExitUsage;
}

// The forward speed V and where it came from.
struct Speed {
  double mps = 0.0;
  std::string source;
  std::string run_name;
};

// The member `key` of `object`, or nullptr when `object` is no object or has none.
const nlohmann::json* JsonAt(const nlohmann::json& object, const std::string& key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// V from the run's own summary.json: the scenario as it was resolved for the run (overrides
// included), which is what produced the trace. Only trusted when its trace_csv_sha256 is the
// SHA-256 of this trace.csv: a summary left over from another run in the same folder would give
// the wrong sideslip without any sign of it. nullopt with `why` when it cannot be used.
std::optional<Speed> SpeedFromSummary(const std::string& summary_path,
                                      const std::string& trace_path, std::string* why) {
  if (!fs::exists(summary_path)) {
    *why = summary_path + " does not exist";
    return std::nullopt;
  }
  nlohmann::json summary;
  try {
    summary = config::LoadJsonFile(summary_path);
  } catch (const config::ConfigError& e) {
    *why = e.what();
    return std::nullopt;
  }
  const nlohmann::json* scenario = JsonAt(summary, "scenario");
  const nlohmann::json* speed = scenario == nullptr ? nullptr : JsonAt(*scenario, "speed_mps");
  if (speed == nullptr) {
    *why = summary_path + " has no scenario.speed_mps";
    return std::nullopt;
  }
  const nlohmann::json* sha = JsonAt(summary, "trace_csv_sha256");
  if (sha == nullptr || !sha->is_string() ||
      sha->get<std::string>() != scenario::Sha256OfFile(trace_path)) {
    *why = summary_path +
           (sha != nullptr ? "'s trace_csv_sha256 is not the SHA-256 of "
                           : " records no trace_csv_sha256 to tie it to ") +
           trace_path;
    return std::nullopt;
  }
  if (!speed->is_number()) {
    *why = summary_path + ": scenario.speed_mps is not a number";
    return std::nullopt;
  }
  Speed s;
  s.mps = speed->get<double>();
  s.source = summary_path + " (scenario.speed_mps; its trace_csv_sha256 matches the trace)";
  if (const nlohmann::json* name = JsonAt(summary, "name"); name != nullptr && name->is_string()) {
    s.run_name = name->get<std::string>();
  }
  return s;
}

// Reads the header and checks every row: gnuplot would take a short row's missing columns as
// undefined and draw a figure with holes instead of failing. Returns the data row count, or -1
// with `error` set.
long long ReadTraceHeader(const std::string& path, std::vector<std::string>* header,
                          std::string* error) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line)) {
    *error = path + ": cannot read a header line";
    return -1;
  }
  *header = report::SplitCsvHeader(line);
  long long rows = 0;
  for (long long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = monitor::SplitCsvLine(line);
    if (cells.size() != header->size()) {
      *error = path + ": line " + std::to_string(number) + " has " + std::to_string(cells.size()) +
               " fields, the header " + std::to_string(header->size());
      return -1;
    }
    // Every cell a number (the one rule of the project's CSV files): gnuplot would draw a hole.
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      std::string why;
      if (!monitor::ParseCsvNumber(cells[c], &v, &why)) {
        *error = path + ": line " + std::to_string(number) + ", column " + (*header)[c] + ": '" +
                 cells[c] + "' is " + why;
        return -1;
      }
    }
    ++rows;
  }
  return rows;
}

int Plot(const PlotArgs& args) {
  const std::string trace_path = args.dir + "/trace.csv";
  if (!fs::is_regular_file(trace_path)) return BadInput(trace_path + ": no such file");
  std::vector<std::string> header;
  std::string error;
  const long long rows = ReadTraceHeader(trace_path, &header, &error);
  if (rows < 0) return BadInput(error);
  if (rows < 2) {
    return BadInput(trace_path + ": " + std::to_string(rows) +
                    " data rows; a figure against time needs at least 2");
  }

  // The columns first: a trace that cannot be drawn is refused whatever the speed.
  std::string missing;
  fs::path dir_path(args.dir);
  if (!dir_path.has_filename()) dir_path = dir_path.parent_path();  // DIR/ names DIR
  const std::string dir_name = dir_path.filename().string();
  if (report::TraceFigures(header, "", &missing).empty()) {
    return BadInput(trace_path + ": no column '" + missing + "' in the header");
  }
  std::optional<Speed> speed;
  if (!args.scenario.empty()) {
    const scenario::Scenario scenario = scenario::LoadScenario(args.scenario);
    speed = Speed{scenario.speed_mps, args.scenario + " (speed_mps, as given by --scenario)",
                  scenario.name};
  } else {
    std::string why;
    speed = SpeedFromSummary(args.dir + "/summary.json", trace_path, &why);
    if (!speed) {
      return BadInput("the sideslip atan2(v, V) needs the forward speed V, and " + why +
                      "; give the run's scenario with --scenario FILE");
    }
  }
  const std::vector<report::PlotFigure> figures =
      report::TraceFigures(header, speed->run_name.empty() ? dir_name : speed->run_name, &missing);

  const std::string out = args.out.empty() ? args.dir + "/plots" : args.out;
  fs::create_directories(out);
  // Absolute paths in the script, so that it can be run again from anywhere to restyle a figure.
  const std::string script_path = out + "/plots.gp";
  {
    std::ofstream script(script_path);
    script << report::TracePlotScript(figures, fs::absolute(trace_path).string(),
                                      fs::absolute(out).string(), speed->mps, speed->source);
    if (!script) {
      log::Error("failed: cannot write {}", script_path);
      return kExitFailed;
    }
  }
  std::printf("plot: V = %s m/s from %s\n", monitor::FormatDouble(speed->mps).c_str(),
              speed->source.c_str());
  const std::vector<std::string> files = report::TracePlotFiles(figures, out);
  if (!report::RunGnuplot(script_path, &error) || !report::CheckFilesWritten(files, &error)) {
    log::Error("failed: {}", error);
    return kExitFailed;
  }
  for (const std::string& f : files) std::printf("wrote %s\n", f.c_str());
  std::printf("gnuplot script: %s\n", script_path.c_str());
  return kExitDone;
}

}  // namespace

void RegisterPlotCommand(CLI::App& app, CommandRegistry* registry) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* sub = app.add_subcommand(
      "plot", "Draw the figures of a run's trace.csv against time (PNG and SVG, with gnuplot)");
  sub->add_option("dir", args->dir, "run folder holding trace.csv (and summary.json)")->required();
  sub->add_option("--out", args->out, "folder of the figures (default DIR/plots)")
      ->check(NonEmpty());
  sub->add_option("--scenario", args->scenario,
                  "the run's scenario file, for the speed V when DIR/summary.json cannot give it");
  registry->Add(sub, [args] { return Plot(*args); });
}

}  // namespace roadrig::cli
