// `roadrig run SCENARIO`: one scenario in process; trace.csv, summary.json and the metrics table.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/progress.h"
#include "config/folder_lock.h"
#include "config/whole_file.h"
#include "monitor/node/records.h"
#include "monitor/recording/inputs_file.h"
#include "monitor/recording/trace_file.h"
#include "runtime/log.h"
#include "runtime/node_common.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace roadrig::cli {

namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> overrides;
  std::string inputs;
  bool quiet = false;
  std::string expect;  // --expect FILE
  std::string junit;   // --junit FILE
};

// Thrown out of the simulation's row callback once SIGINT or SIGTERM arrived: not an error, the
// way out of the integration between two rows (no solver call is under way then).
struct Stopped {};

// A run stopped by a signal: its rows so far closed whole, failure.json saying so, exit 1.
int StoppedRun(const std::string& out, monitor::TraceWriter* trace, monitor::InputsWriter* inputs) {
  std::string error;
  const std::string trace_path = out + "/trace.csv";
  if (!trace->Close(&error) || !inputs->Close(&error)) {
    log::Error("failed: stopped, and {}", error);
    return kExitFailed;
  }
  std::string why;
  if (!monitor_node::WriteJsonFile(out + "/failure.json",
                                   monitor_node::FailureJson("stopped", nullptr, "trace.csv"),
                                   &why)) {
    log::Error("{}", why);
  }
  log::Error("failed: stopped; the trace up to here is in {}", trace_path);
  return kExitFailed;
}

int RunScenarioCommand(const RunArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (!args.inputs.empty()) overrides.push_back("inputs=" + args.inputs);  // the flag wins
  const scenario::Scenario scenario = scenario::LoadScenario(args.scenario, overrides);
  sim::CheckExpectOptions(scenario, args.expect, args.junit);  // refused before the run
  const std::string out = args.out.empty() ? "results/" + scenario.name : args.out;
  sim::CheckOutputPaths(out, args.junit);
  const plant::Model model = scenario::MakeModel(scenario);
  std::filesystem::create_directories(out);
  const config::FolderLock held = config::FolderLock::Take(out);  // before its first row
  config::RemoveEarlierVerdicts(out);
  const std::string trace_path = out + "/trace.csv";
  monitor::TraceWriter trace;
  std::string error;
  if (!trace.Open(trace_path, false, &error)) {
    log::Error("failed: {}", error);
    return kExitFailed;
  }
  // Every exchange sample the plant sees, for `roadrig replay` (none with analytic inputs).
  const bool sampled = scenario.closed_loop || scenario.inputs == scenario::InputMode::kSampled;
  const std::string inputs_path = out + "/inputs.csv";
  monitor::InputsWriter inputs;
  if (sampled && !inputs.Open(inputs_path, false, &error)) {
    log::Error("failed: {}", error);
    return kExitFailed;
  }
  if (!sampled) std::filesystem::remove(inputs_path);  // not one of an earlier run
  Progress progress(scenario.duration_s, !args.quiet && ::isatty(STDERR_FILENO) == 1);
  // SIGINT and SIGTERM stop the run between two rows (Stopped, below), as they stop a launch.
  node::InstallStopHandlers();
  const auto start = std::chrono::steady_clock::now();
  bool write_ok = true;
  plant::SimulationResult result;
  try {
    result = sim::RunScenario(
        scenario, model,
        [&](const plant::StepSample& s) {
          if (node::StopRequested()) throw Stopped{};
          write_ok = trace.Write(sim::TraceRowValues(s)) && write_ok;
          progress.Update(s.t_s);
        },
        false,
        [&](long long k, double t_k, const plant::InputSample& in) {
          write_ok = inputs.Write({static_cast<std::uint64_t>(k), t_k, in.u_m, in.ud_m_per_s,
                                   in.delta_rad}) &&
                     write_ok;
        });
  } catch (const plant::IntegratorError& e) {  // the run could not be set up: no row written
    log::Error("failed: {}: {} (the trace up to there is in {})", args.scenario, e.what(),
               trace_path);
    return kExitFailed;
  } catch (const Stopped&) {
    progress.Finish();
    return StoppedRun(out, &trace, &inputs);
  }
  // From here on a signal ends the process at once again, as before the run.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.Finish();
  if (!trace.Close(&error) || !inputs.Close(&error) || !write_ok) {
    log::Error("failed: {}", error.empty() ? trace_path : error);
    return kExitFailed;
  }
  if (!result.ok) {
    log::Error("failed: {}: {} (the trace up to there is in {})", args.scenario, result.error,
               trace_path);
    return kExitFailed;
  }
  const std::string summary_path = out + "/summary.json";
  if (std::string why; !config::WriteWholeFile(
          summary_path,
          sim::SummaryJson(scenario, result.metrics, scenario::Sha256OfFile(trace_path)), &why)) {
    log::Error("failed: {}", why);
    return kExitFailed;
  }
  if (!args.quiet) {
    std::printf("%s: %.6g s at %.6g m/s, %s inputs, %.4g s wall (%.0fx real time)\n",
                scenario.name.c_str(), scenario.duration_s, scenario.speed_mps,
                scenario.closed_loop                               ? "closed-loop"
                : scenario.inputs == scenario::InputMode::kSampled ? "sampled"
                                                                   : "analytic",
                wall_s, scenario.duration_s / wall_s);
    PrintMetricsTable(result.metrics);
  }
  std::printf("results: %s %s%s\n", trace_path.c_str(), summary_path.c_str(),
              sampled ? (" " + inputs_path).c_str() : "");
  return JudgeAfterRun(out, !scenario.expect.empty(), args.expect, args.junit);
}

}  // namespace

void RegisterRunCommand(CLI::App& app, CommandRegistry* registry) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run one scenario in process");
  sub->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
  sub->add_option("--out", args->out, "output folder (default results/NAME)")->check(NonEmpty());
  sub->add_option("--set", args->overrides, "override a key of the resolved scenario: KEY=VALUE")
      ->take_all();
  sub->add_option("--inputs", args->inputs, "sampled (exchange contract) or analytic")
      ->check(CLI::IsMember({"sampled", "analytic"}));
  sub->add_flag("--quiet", args->quiet, "print only where the results are");
  AddExpectOptions(sub, &args->expect, &args->junit);
  registry->Add(sub, [args] { return RunScenarioCommand(*args); });
}

}  // namespace roadrig::cli
