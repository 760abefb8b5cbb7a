// `roadrig report paper [--out DIR] [--jobs N] [--claims FILE]`: the sweeps of docs/model.md 12.2
// run in process and drawn as the paper's figures, with tables and the verdicts of the claims of
// docs/model.md 11.7 (report/paper_claims.yaml, report/paper_report.h).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/data_files.h"
#include "config/whole_file.h"
#include "report/gnuplot.h"
#include "report/paper_claims.h"
#include "report/paper_report.h"
#include "runtime/log.h"
#include "scenario/scenario.h"
#include "sim/run.h"
#include "sim/sweep.h"

namespace roadrig::cli {

namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string name;
  std::string out;
  std::string claims;  ///< the claims file; empty: PaperClaimsFile()
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
};

// Whole or not at all (config::WriteWholeFile); the reason of a failure is logged.
bool WriteText(const std::string& path, const std::string& text) {
  std::string why;
  if (config::WriteWholeFile(path, text, &why)) return true;
  log::Error("{}", why);
  return false;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int Report(const ReportArgs& args) {
  if (args.jobs < 1) {
    log::Error("--jobs must be >= 1");
    return kExitUsage;
  }
  const auto start = std::chrono::steady_clock::now();
  // The claims first: a broken claims file fails before the sweep runs (ConfigError: exit 2).
  const std::vector<report::Claim> claims =
      report::LoadPaperClaims(args.claims.empty() ? PaperClaimsFile() : args.claims);
  const std::string sweep_file = PaperSweepFile();
  const sim::SweepFile sweep = sim::LoadSweep(sweep_file);
  const std::vector<sim::SweepCase> cases = sim::EnumerateCases(sweep);

  // The baseline of each scenario (the sweep's common overrides, none of its own): c_both is
  // drawn as the scale of its dampers, and the report says which input mode the cases used.
  std::map<std::string, report::DampingBaseline> baselines;
  std::string inputs;
  for (const sim::SweepCase& c : cases) {
    if (baselines.count(c.scenario) != 0) continue;
    const scenario::Scenario s = scenario::LoadScenario(c.scenario_file, sweep.overrides);
    baselines[c.scenario] = {s.vehicle.cf_n_s_per_m, s.vehicle.cr_n_s_per_m};
    const std::string mode = s.closed_loop                               ? "closed_loop"
                             : s.inputs == scenario::InputMode::kSampled ? "sampled"
                                                                         : "analytic";
    if (inputs.find(mode) == std::string::npos) inputs += (inputs.empty() ? "" : ", ") + mode;
  }

  std::printf("report paper: %zu cases of %s on %d jobs\n", cases.size(), sweep_file.c_str(),
              args.jobs);
  std::fflush(stdout);
  const auto sweep_start = std::chrono::steady_clock::now();
  const std::vector<sim::CaseResult> results = sim::RunCases(cases, args.jobs);
  const double sweep_s = SecondsSince(sweep_start);
  int failed = 0;
  for (const sim::CaseResult& r : results) {
    if (r.ok) continue;
    ++failed;
    log::Error("case {} failed: {}", r.c.id, r.error);
  }
  if (failed > 0) {
    log::Error("failed: {} of {} cases failed; no report written", failed, results.size());
    return kExitFailed;
  }

  report::PaperReport report;
  try {
    report = report::BuildPaperReport(results, baselines, claims);
  } catch (const report::ReportError& e) {
    // The sweep file ran but lacks what the paper's figures need (an edited paper.yaml).
    log::Error("{}: {}", sweep_file, e.what());
    return kExitUsage;
  }

  const std::string out = args.out.empty() ? "results/report_paper" : args.out;
  fs::create_directories(out);
  const std::string abs_out = fs::absolute(out).string();
  std::vector<std::pair<std::string, std::string>> texts = {
      {out + "/results.csv", sim::ResultsCsv(results)},
      {out + "/report.gp", report::ReportGnuplotScript(report, abs_out)}};
  for (const report::Figure& f : report.figures) {
    texts.emplace_back(out + "/" + f.id + ".csv", report::FigureCsv(f));
  }
  for (const auto& [path, text] : texts) {
    if (!WriteText(path, text)) {
      log::Error("failed: cannot write {}", path);
      return kExitFailed;
    }
  }
  const auto plot_start = std::chrono::steady_clock::now();
  std::string error;
  if (!report::RunGnuplot(out + "/report.gp", &error) ||
      !report::CheckFilesWritten(report::ReportImages(report, out), &error)) {
    log::Error("failed: {}", error);
    return kExitFailed;
  }
  const double plot_s = SecondsSince(plot_start);
  // The page last: a report.html on disk means that its figures are there too.
  const report::ReportContext context{sweep_file, inputs, sim::CodeVersion(), results.size()};
  const std::string html_path = out + "/report.html";
  if (!WriteText(html_path, report::ReportHtml(report, context))) {
    log::Error("failed: cannot write {}", html_path);
    return kExitFailed;
  }

  int holding = 0;
  for (const report::ClaimVerdict& v : report.verdicts) {
    holding += v.verdict.holds ? 1 : 0;
    std::printf("%s %-4s %-7s %-31s %s\n", v.claim.id.c_str(), v.key.scenario.c_str(),
                v.key.sweep.c_str(), v.key.metric.c_str(),
                v.verdict.holds ? "holds" : "does not hold");
  }
  std::printf("%d of %zu series hold the paper's claimed trend\n", holding, report.verdicts.size());
  std::printf("sweep %.3g s, gnuplot %.3g s, total %.3g s\n", sweep_s, plot_s, SecondsSince(start));
  std::printf("wrote %s (%zu figures, their CSVs, results.csv)\n", html_path.c_str(),
              report.figures.size());
  return kExitDone;
}

}  // namespace

void RegisterReportCommand(CLI::App& app, CommandRegistry* registry) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report", "Run the paper's sweeps and write its figures with verdicts (report.html)");
  sub->add_option("name", args->name, "the report: paper (docs/model.md 12.2 and 11.7)")
      ->required()
      ->check(CLI::IsMember({"paper"}));
  sub->add_option("--out", args->out, "output folder (default results/report_paper)")
      ->check(NonEmpty());
  sub->add_option("--jobs", args->jobs, "threads for the sweep")->capture_default_str();
  sub->add_option("--claims", args->claims,
                  "the paper's claims to judge (default report/paper_claims.yaml)");
  registry->Add(sub, [args] { return Report(*args); });
}

}  // namespace roadrig::cli
