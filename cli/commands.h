#pragma once
// Subcommands of the roadrig binary. Each registers its options on the CLI11 app and the action
// to run once parsing succeeded.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "sim/check.h"

namespace roadrig::cli {

inline constexpr int kExitDone = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

/// Checks of option values, refused at parsing (exit 2), naming the option and the rule.
/// A finite number in [min, max] (CLI::Range lets NaN through); `min_open`: min itself refused.
CLI::Validator FiniteIn(double min, double max, bool min_open = false);
/// A run id: 1 to 31 characters (the partition and CommonHeader.run_id), none a space, a
/// control character or a character of a partition pattern (* ? [ ] \).
CLI::Validator RunIdCheck();
/// An IPv4 address in dotted decimal ("10.0.0.2").
CLI::Validator Ipv4Check();
/// A value that is not empty (`--out ""`).
CLI::Validator NonEmpty();

/// The action of the subcommand that was chosen on the command line.
class CommandRegistry {
 public:
  void Add(CLI::App* sub, std::function<int()> action);
  /// Runs the chosen subcommand's action; its return value is the exit code.
  int Run() const;

 private:
  struct Entry {
    CLI::App* sub;
    std::function<int()> action;
  };
  std::vector<Entry> entries_;
};

/// `roadrig run SCENARIO`: one scenario in process (trace.csv, summary.json, metrics).
void RegisterRunCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig replay DIR`: a recording's inputs fed back into the plant, compared bit for bit.
void RegisterReplayCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig sweep SWEEPFILE` and `roadrig sweep merge DIR...`.
void RegisterSweepCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig plant|road|driver|monitor SCENARIO` and `roadrig launch SCENARIO`.
void RegisterNodeCommands(CLI::App& app, CommandRegistry* registry);

/// `roadrig case NAME`: one of the paper's runs of docs/model.md 12.1, in process, with its
/// metrics.
void RegisterCaseCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig plot DIR`: the figures of a run's trace.csv against time (PNG and SVG, gnuplot).
void RegisterPlotCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig doctor`: a lab's preflight (processes, hosts, round trips, what is missing).
void RegisterDoctorCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig security init|add-driver|renew DIR`: a lab's DDS Security folder (docs/security.md).
void RegisterSecurityCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig describe SCENARIO`: parameter hash, grid, topics and QoS for a process of another
/// author (docs/protocol.md).
void RegisterDescribeCommand(CLI::App& app, CommandRegistry* registry);

/// `roadrig check DIR`: a recording judged against expectations (docs/ci.md).
void RegisterCheckCommand(CLI::App& app, CommandRegistry* registry);
/// Prints every outcome of `result` with its value, writes JUnit XML to `junit` when given:
/// kExitDone when all passed, else kExitFailed (the failed ones named in the log).
int ReportCheck(const sim::CheckResult& result, const std::string& junit);
/// The end of `roadrig run` and `roadrig launch` in DIR: judged when the scenario has an expect
/// block (`scenario_expects`), or `expect` (a file) or `junit` is given; kExitDone when there is
/// nothing to judge. Throws config::ConfigError as sim::CheckRecording.
int JudgeAfterRun(const std::string& dir, bool scenario_expects, const std::string& expect,
                  const std::string& junit);

/// --expect FILE and --junit FILE of run and launch.
void AddExpectOptions(CLI::App* sub, std::string* expect, std::string* junit);

/// `roadrig report paper`: the paper's sweeps as figures, tables and verdicts (report.html).
void RegisterReportCommand(CLI::App& app, CommandRegistry* registry);

}  // namespace roadrig::cli
