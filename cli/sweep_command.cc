// `roadrig sweep SWEEPFILE` and `roadrig sweep merge DIR...`: parameter sweeps in process.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "config/config_error.h"
#include "config/json_file.h"
#include "config/text_file.h"
#include "config/whole_file.h"
#include "monitor/core/csv_format.h"
#include "runtime/log.h"
#include "sim/run.h"
#include "sim/sweep.h"

namespace roadrig::cli {

namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string file;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string shard = "1/1";
  std::string out;
  std::vector<std::string> overrides;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

// Whole or not at all (config::WriteWholeFile); the reason of a failure is logged.
bool WriteFile(const std::string& path, const std::string& text) {
  std::string why;
  if (config::WriteWholeFile(path, text, &why)) return true;
  log::Error("{}", why);
  return false;
}

std::string ReadFile(const std::string& path) {
  return config::ReadTextFile(path, config::kCsvFileLimit, "a results table");
}

// The cells of a results.csv row: split at commas, but not inside the quoted settings.
std::vector<std::string> RowCells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

// Every row of a shard's results.csv is a case that ran, with its summary beside it, whose
// metrics are the row's: a shard without its runs, a summary of another case, or a row whose
// results are not numbers is refused, naming the file (docs/cli.md, "roadrig sweep").
void CheckShard(const std::string& dir, const std::string& table) {
  const std::string table_path = dir + "/results.csv";
  const std::vector<std::pair<std::string, double>> names = sim::MetricRows(plant::Metrics{});
  std::istringstream in(table);
  std::string line;
  std::getline(in, line);  // the header (MergeResults compares them)
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = RowCells(line);
    const std::string where = table_path + ":" + std::to_string(number);
    if (cells.size() != 6 + names.size()) {
      throw config::ConfigError(
          where, "",
          std::to_string(cells.size()) + " columns, not " + std::to_string(6 + names.size()));
    }
    const std::string& id = cells[1];
    if (cells[5] != "1") {
      throw config::ConfigError(where, "ok",
                                "case " + cells[0] + " (" + id +
                                    ") failed in its shard: run the shard again before merging");
    }
    const std::string summary_path = dir + "/runs/" + id + "/summary.json";
    const nlohmann::json summary = config::LoadJsonFile(summary_path);
    const nlohmann::json metrics = summary.is_object() && summary.contains("metrics")
                                       ? summary["metrics"]
                                       : nlohmann::json::object();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string& cell = cells[6 + i];
      double v = 0.0;
      std::string why;
      if (!monitor::ParseCsvNumber(cell, &v, &why)) {
        throw config::ConfigError(where, names[i].first, "'" + cell + "' is " + why);
      }
      const nlohmann::json* recorded = metrics.is_object() && metrics.contains(names[i].first)
                                           ? &metrics[names[i].first]
                                           : nullptr;
      const std::string got = recorded != nullptr && recorded->is_number()
                                  ? monitor::FormatDouble(recorded->get<double>())
                                  : std::string("(missing)");
      if (got != monitor::FormatDouble(v)) {
        throw config::ConfigError(summary_path, "metrics." + names[i].first,
                                  got + ", but the row of case " + cells[0] + " in " + table_path +
                                      " says " + cell + " (not this case's summary)");
      }
    }
  }
}

int RunSweep(const SweepArgs& args) {
  if (args.file.empty()) {
    log::Error("sweep: give a SWEEPFILE (or: sweep merge DIR...)");
    return kExitUsage;
  }
  int shard = 0, shards = 0;
  char rest = 0;
  if (std::sscanf(args.shard.c_str(), "%d/%d%c", &shard, &shards, &rest) != 2 || shards < 1 ||
      shard < 1 || shard > shards) {
    log::Error("--shard: '{}' is not I/N with 1 <= I <= N", args.shard);
    return kExitUsage;
  }
  if (args.jobs < 1) {
    log::Error("--jobs must be >= 1");
    return kExitUsage;
  }
  const sim::SweepFile sweep = sim::LoadSweep(args.file);
  const std::vector<sim::SweepCase> all = sim::EnumerateCases(sweep, args.overrides);
  const std::vector<sim::SweepCase> mine = sim::ShardCases(all, shard, shards);
  const std::string out = args.out.empty() ? "results/sweep_" + sweep.name : args.out;
  fs::create_directories(out + "/runs");
  int threads_used = 0;
  std::printf("sweep %s: %zu of %zu cases (shard %d/%d) on %d jobs\n", sweep.name.c_str(),
              mine.size(), all.size(), shard, shards, args.jobs);
  std::fflush(stdout);
  const std::vector<sim::CaseResult> results = sim::RunCases(mine, args.jobs, &threads_used);
  int failed = 0;
  for (const sim::CaseResult& r : results) {
    if (!r.ok) {
      ++failed;
      log::Error("case {} failed: {}", r.c.id, r.error);
      continue;
    }
    fs::create_directories(out + "/runs/" + r.c.id);
    if (!WriteFile(out + "/runs/" + r.c.id + "/summary.json", r.summary_json)) ++failed;
  }
  const bool table_ok = WriteFile(out + "/results.csv", sim::ResultsCsv(results));
  nlohmann::ordered_json info;
  info["name"] = sweep.name;
  info["cases_total"] = all.size();
  info["cases_run"] = results.size();
  info["shard"] = std::to_string(shard) + "/" + std::to_string(shards);
  info["jobs"] = args.jobs;
  info["threads_used"] = threads_used;
  info["failed"] = failed;
  WriteFile(out + "/sweep.json",
            info.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
  std::printf("results: %s/results.csv (%d threads ran cases, %d failed)\n", out.c_str(),
              threads_used, failed);
  return failed == 0 && table_ok ? kExitDone : kExitFailed;
}

int MergeSweep(const SweepArgs& args) {
  std::vector<std::string> tables;
  std::vector<std::string> files;  // of the tables, for MergeResults's errors
  long long total = -1;
  for (const std::string& dir : args.merge_dirs) {
    const std::string info_path = dir + "/sweep.json";
    const nlohmann::json info = config::LoadJsonFile(info_path);
    const auto cases_total = info.is_object() ? info.find("cases_total") : info.end();
    if (cases_total == info.end() || !cases_total->is_number_unsigned()) {
      throw config::ConfigError(info_path, "cases_total", "missing, or not a whole number");
    }
    const auto t = cases_total->get<long long>();
    if (total >= 0 && t != total) {
      throw config::ConfigError(dir + "/sweep.json", "cases_total", "shards of different sweeps");
    }
    total = t;
    files.push_back(dir + "/results.csv");
    tables.push_back(ReadFile(files.back()));
    CheckShard(dir, tables.back());
  }
  // A foreign, repeated or missing row: config::ConfigError, exit 2 (bad input).
  const std::string merged = sim::MergeResults(tables, static_cast<int>(total), files);
  fs::create_directories(args.merge_out + "/runs");
  for (const std::string& dir : args.merge_dirs) {
    if (!fs::exists(dir + "/runs")) continue;
    for (const auto& run : fs::directory_iterator(dir + "/runs")) {
      fs::copy(run.path(), args.merge_out + "/runs/" + run.path().filename().string(),
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  WriteFile(args.merge_out + "/results.csv", merged);
  std::printf("results: %s/results.csv (%lld cases from %zu shards)\n", args.merge_out.c_str(),
              total, args.merge_dirs.size());
  return kExitDone;
}

}  // namespace

void RegisterSweepCommand(CLI::App& app, CommandRegistry* registry) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub =
      app.add_subcommand("sweep", "Run a parameter sweep (docs/model.md 12.2) in process");
  sub->add_option("sweepfile", args->file, "sweep file (YAML)");
  sub->add_option("--jobs", args->jobs, "threads")->capture_default_str();
  sub->add_option("--shard", args->shard, "run every N-th case from the I-th: I/N")
      ->capture_default_str();
  sub->add_option("--out", args->out, "output folder (default results/sweep_NAME)")
      ->check(NonEmpty());
  sub->add_option("--set", args->overrides, "override a key of every case: KEY=VALUE")->take_all();
  CLI::App* merge = sub->add_subcommand("merge", "Join the results of shards into one table");
  merge->add_option("dirs", args->merge_dirs, "shard output folders")->required();
  merge->add_option("--out", args->merge_out, "output folder")->required()->check(NonEmpty());
  registry->Add(merge, [args] { return MergeSweep(*args); });
  registry->Add(sub, [args] { return RunSweep(*args); });
}

}  // namespace roadrig::cli
