#pragma once
// Parameter sweeps (docs/model.md 12.2): a sweep file names scenarios and factors; every case is
// one scenario with a set of overrides. Cases run on threads and are written in case order, so the
// results are the same bytes for any number of jobs; shards split the cases across machines.

#include <cstdint>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "plant/core/metrics.h"

namespace roadrig::sim {

/// A sweep of more cases than this is refused before one is made, unless the sweep file says
/// `allow_large_run: true` (a grid of 10^9 cases is a typo, not a study).
inline constexpr std::uint64_t kMaxSweepCases = 100000;

/// One factor: a scenario key and the values it takes.
struct SweepFactor {
  std::string key;
  std::vector<std::string> values;  ///< YAML text of each value
};

/// One sweep of a sweep file: factors varied together (`set`, zipped: all the same length) and
/// factors crossed with them and each other (`grid`, a full factorial).
struct SweepSpec {
  std::string name;
  std::vector<SweepFactor> together;
  std::vector<SweepFactor> grid;
  std::vector<std::string> scenarios;  ///< empty: the file's scenarios
};

struct SweepFile {
  std::string file;
  std::string name;
  /// `allow_large_run: true`: more than kMaxSweepCases cases are meant (EnumerateCases).
  bool allow_large_run = false;
  std::vector<std::string> scenarios;  ///< paths, resolved against the sweep file
  std::vector<std::string> overrides;  ///< applied to every case before its own
  std::vector<SweepSpec> sweeps;
};

/// One case: a scenario and its overrides.
struct SweepCase {
  int index = 0;   ///< position in the whole sweep, from 0
  std::string id;  ///< SCENARIO-SWEEP-N (N from 1)
  std::string sweep;
  std::string scenario_file;
  std::string scenario;                ///< the scenario's name
  std::vector<std::string> settings;   ///< the sweep's own KEY=VALUE overrides
  std::vector<std::string> overrides;  ///< all overrides, as applied
};

/// Reads a sweep file; throws config::ConfigError naming the file and key.
SweepFile LoadSweep(const std::string& path);

/// Every case of a sweep, in the normative order: scenario, then sweep, then value (the first
/// factor slowest). Every case's scenario is loaded once here, so a bad case stops the sweep
/// before anything runs (config::ConfigError).
std::vector<SweepCase> EnumerateCases(const SweepFile& sweep,
                                      const std::vector<std::string>& extra_overrides = {});

/// What one case gave.
struct CaseResult {
  SweepCase c;
  bool ok = false;
  std::string error;
  plant::Metrics metrics;
  std::string summary_json;
};

/// The cases of shard `shard` of `shards` (1-based): every shards-th case from shard - 1.
std::vector<SweepCase> ShardCases(const std::vector<SweepCase>& cases, int shard, int shards);

/// Runs `cases` on `jobs` threads. Results come back in case order whatever the threads did;
/// `threads_used` (optional) receives the number of distinct threads that ran a case.
std::vector<CaseResult> RunCases(const std::vector<SweepCase>& cases, int jobs,
                                 int* threads_used = nullptr);

/// The results table: one header line, one row per case in case order, metrics as %.17g.
std::string ResultsCsv(const std::vector<CaseResult>& results);

/// Joins the results tables of shards (each with its header) into the table one run of all the
/// cases writes. `total` is the number of cases of the whole sweep; `files[i]` names `tables[i]`
/// in errors. Throws config::ConfigError naming the table for a foreign or duplicated row (the
/// shards, for a missing one).
std::string MergeResults(const std::vector<std::string>& tables, int total,
                         const std::vector<std::string>& files);

}  // namespace roadrig::sim
