#include "sim/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "config/config_error.h"
#include "config/yaml_file.h"
#include "monitor/core/csv_format.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace roadrig::sim {

namespace {

using config::ConfigError;
namespace fs = std::filesystem;

std::string ValueText(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}

std::vector<SweepFactor> ReadFactors(const YAML::Node& node, const std::string& file,
                                     const std::string& where) {
  std::vector<SweepFactor> out;
  if (!node) return out;
  if (!node.IsMap()) throw ConfigError(file, where, "expected a mapping of KEY: [values]");
  for (const auto& entry : node) {
    SweepFactor f;
    f.key = entry.first.as<std::string>();
    if (!entry.second.IsSequence() || entry.second.size() == 0) {
      throw ConfigError(file, where + "." + f.key, "expected a non-empty list of values");
    }
    for (const auto& v : entry.second) f.values.push_back(ValueText(v));
    out.push_back(std::move(f));
  }
  return out;
}

void CheckKeys(const YAML::Node& node, const std::set<std::string>& allowed,
               const std::string& file, const std::string& where) {
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (allowed.count(key) == 0) {
      throw ConfigError(file, where.empty() ? key : where + "." + key, "unknown key");
    }
  }
}

std::vector<std::string> ScenarioList(const YAML::Node& node, const std::string& file,
                                      const std::string& key) {
  if (!node.IsSequence() || node.size() == 0) {
    throw ConfigError(file, key, "expected a non-empty list of scenario files");
  }
  std::vector<std::string> out;
  const fs::path base = fs::path(file).parent_path();
  for (const auto& v : node) {
    const fs::path p = fs::path(v.as<std::string>()).is_absolute() ? fs::path(v.as<std::string>())
                                                                   : base / v.as<std::string>();
    if (!fs::exists(p)) throw ConfigError(file, key, "no such file: " + p.string());
    out.push_back(p.lexically_normal().string());
  }
  return out;
}

}  // namespace

SweepFile LoadSweep(const std::string& path) {
  if (!fs::exists(path)) throw ConfigError(path, "", "no such file");
  const YAML::Node root = config::LoadYamlFile(path);
  if (!root.IsMap()) throw ConfigError(path, "", "expected a mapping");
  CheckKeys(root, {"name", "description", "scenarios", "set", "sweeps", "allow_large_run"}, path,
            "");
  SweepFile s;
  s.file = path;
  if (root["allow_large_run"]) {
    if (!root["allow_large_run"].IsScalar() ||
        (root["allow_large_run"].as<std::string>() != "true" &&
         root["allow_large_run"].as<std::string>() != "false")) {
      throw ConfigError(path, "allow_large_run", "expected true or false");
    }
    s.allow_large_run = root["allow_large_run"].as<std::string>() == "true";
  }
  s.name = root["name"] ? root["name"].as<std::string>() : fs::path(path).stem().string();
  if (!root["scenarios"]) throw ConfigError(path, "scenarios", "missing key");
  s.scenarios = ScenarioList(root["scenarios"], path, "scenarios");
  if (root["set"]) {
    if (!root["set"].IsMap()) throw ConfigError(path, "set", "expected a mapping of KEY: value");
    for (const auto& e : root["set"]) {
      s.overrides.push_back(e.first.as<std::string>() + "=" + ValueText(e.second));
    }
  }
  if (!root["sweeps"] || !root["sweeps"].IsSequence()) {
    throw ConfigError(path, "sweeps", "expected a list of sweeps");
  }
  for (std::size_t i = 0; i < root["sweeps"].size(); ++i) {
    const YAML::Node n = root["sweeps"][i];
    const std::string where = "sweeps[" + std::to_string(i) + "]";
    if (!n.IsMap()) throw ConfigError(path, where, "expected a mapping");
    CheckKeys(n, {"name", "set", "grid", "scenarios"}, path, where);
    SweepSpec spec;
    if (!n["name"]) throw ConfigError(path, where + ".name", "missing key");
    spec.name = n["name"].as<std::string>();
    spec.together = ReadFactors(n["set"], path, where + ".set");
    spec.grid = ReadFactors(n["grid"], path, where + ".grid");
    if (spec.together.empty() && spec.grid.empty()) {
      throw ConfigError(path, where, "a sweep needs 'set' or 'grid' factors");
    }
    for (const SweepFactor& f : spec.together) {
      if (f.values.size() != spec.together.front().values.size()) {
        throw ConfigError(path, where + ".set." + f.key,
                          "factors varied together need lists of the same length");
      }
    }
    if (n["scenarios"]) spec.scenarios = ScenarioList(n["scenarios"], path, where + ".scenarios");
    s.sweeps.push_back(std::move(spec));
  }
  return s;
}

std::vector<SweepCase> EnumerateCases(const SweepFile& sweep,
                                      const std::vector<std::string>& extra_overrides) {
  std::vector<SweepCase> cases;
  std::vector<std::string> scenario_order = sweep.scenarios;
  for (const SweepSpec& spec : sweep.sweeps) {
    for (const std::string& f : spec.scenarios) {
      if (std::find(scenario_order.begin(), scenario_order.end(), f) == scenario_order.end()) {
        scenario_order.push_back(f);
      }
    }
  }
  // How many cases, counted before one is made (saturating: a product past 2^64 is "too many").
  std::uint64_t count = 0;
  for (const SweepSpec& spec : sweep.sweeps) {
    const std::vector<std::string>& own = spec.scenarios.empty() ? sweep.scenarios : spec.scenarios;
    std::uint64_t product = std::set<std::string>(own.begin(), own.end()).size();  // each once
    const auto times = [&product](std::uint64_t n) {
      product = n != 0 && product > UINT64_MAX / n ? UINT64_MAX : product * n;
    };
    if (!spec.together.empty()) times(spec.together.front().values.size());
    for (const SweepFactor& g : spec.grid) times(g.values.size());
    count = count > UINT64_MAX - product ? UINT64_MAX : count + product;
  }
  std::set<std::string> ids;  // of the cases made so far
  if (count > kMaxSweepCases && !sweep.allow_large_run) {
    throw ConfigError(
        sweep.file, "sweeps",
        (count == UINT64_MAX ? std::string("more than 2^64") : std::to_string(count)) +
            " cases, more than the limit of " + std::to_string(kMaxSweepCases) +
            "; allow_large_run: true in the sweep file to run them");
  }
  for (const std::string& file : scenario_order) {
    for (const SweepSpec& spec : sweep.sweeps) {
      const std::vector<std::string>& own =
          spec.scenarios.empty() ? sweep.scenarios : spec.scenarios;
      if (std::find(own.begin(), own.end(), file) == own.end()) continue;
      // Axes: the factors varied together are one axis; each grid factor is one more.
      std::vector<std::size_t> sizes;
      if (!spec.together.empty()) sizes.push_back(spec.together.front().values.size());
      for (const SweepFactor& g : spec.grid) sizes.push_back(g.values.size());
      std::size_t total = 1;
      for (const std::size_t n : sizes) total *= n;
      for (std::size_t flat = 0; flat < total; ++flat) {
        // Row-major: the last axis changes fastest.
        std::vector<std::size_t> at(sizes.size());
        std::size_t rest = flat;
        for (std::size_t a = sizes.size(); a-- > 0;) {
          at[a] = rest % sizes[a];
          rest /= sizes[a];
        }
        SweepCase c;
        c.sweep = spec.name;
        c.scenario_file = file;
        std::size_t axis = 0;
        if (!spec.together.empty()) {
          for (const SweepFactor& f : spec.together)
            c.settings.push_back(f.key + "=" + f.values[at[0]]);
          axis = 1;
        }
        for (const SweepFactor& g : spec.grid)
          c.settings.push_back(g.key + "=" + g.values[at[axis++]]);
        c.overrides = sweep.overrides;
        c.overrides.insert(c.overrides.end(), extra_overrides.begin(), extra_overrides.end());
        c.overrides.insert(c.overrides.end(), c.settings.begin(), c.settings.end());
        c.scenario = scenario::LoadScenario(file, c.overrides).name;  // validates the case
        c.index = static_cast<int>(cases.size());
        c.id = c.scenario + "-" + spec.name + "-" + std::to_string(flat + 1);
        if (!ids.insert(c.id).second) {
          throw ConfigError(sweep.file, "scenarios",
                            "two cases would be named " + c.id + ": scenario names must differ");
        }
        cases.push_back(std::move(c));
      }
    }
  }
  return cases;
}

std::vector<SweepCase> ShardCases(const std::vector<SweepCase>& cases, int shard, int shards) {
  std::vector<SweepCase> out;
  for (const SweepCase& c : cases) {
    if (c.index % shards == shard - 1) out.push_back(c);
  }
  return out;
}

std::vector<CaseResult> RunCases(const std::vector<SweepCase>& cases, int jobs, int* threads_used) {
  std::vector<CaseResult> results(cases.size());
  std::vector<std::thread::id> ran_on(cases.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      CaseResult& r = results[i];
      r.c = cases[i];
      ran_on[i] = std::this_thread::get_id();
      try {
        const scenario::Scenario s = scenario::LoadScenario(r.c.scenario_file, r.c.overrides);
        const plant::Model model = scenario::MakeModel(s);
        const plant::SimulationResult sim = RunScenario(s, model, nullptr);
        r.ok = sim.ok;
        r.error = sim.error;
        r.metrics = sim.metrics;
        if (sim.ok) r.summary_json = SummaryJson(s, sim.metrics, "");
      } catch (const std::exception& e) {
        r.ok = false;
        r.error = e.what();
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(cases.size())));
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(worker);
  worker();  // the calling thread takes its share
  for (std::thread& t : threads) t.join();
  if (threads_used != nullptr) {
    *threads_used =
        static_cast<int>(std::set<std::thread::id>(ran_on.begin(), ran_on.end()).size());
  }
  return results;
}

std::string ResultsCsv(const std::vector<CaseResult>& results) {
  std::ostringstream out;
  out << "case,id,sweep,scenario,settings,ok";
  for (const auto& [name, value] : MetricRows(plant::Metrics{})) out << "," << name;
  out << "\n";
  for (const CaseResult& r : results) {
    std::string settings;
    for (const std::string& s : r.c.settings) settings += (settings.empty() ? "" : ";") + s;
    out << r.c.index << "," << r.c.id << "," << r.c.sweep << "," << r.c.scenario << ",\""
        << settings << "\"," << (r.ok ? 1 : 0);
    for (const auto& [name, value] : MetricRows(r.metrics)) {
      out << "," << (r.ok ? monitor::FormatDouble(value) : std::string("nan"));
    }
    out << "\n";
  }
  return out.str();
}

std::string MergeResults(const std::vector<std::string>& tables, int total,
                         const std::vector<std::string>& files) {
  const auto file_of = [&files](std::size_t i) {
    return i < files.size() ? files[i] : "results table " + std::to_string(i + 1);
  };
  std::string header;
  std::map<int, std::string> rows;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    std::istringstream in(tables[t]);
    std::string line;
    std::getline(in, line);
    if (header.empty()) header = line;
    if (line != header) {
      throw config::ConfigError(file_of(t), "", "columns differ from those of " + file_of(0));
    }
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      int index = -1;
      try {
        index = std::stoi(line.substr(0, line.find(',')));
      } catch (const std::exception&) {
        throw config::ConfigError(file_of(t), "",
                                  "a row that is not a case: '" + line.substr(0, 40) + "'");
      }
      if (index < 0 || index >= total) {
        throw config::ConfigError(file_of(t), "",
                                  "case " + std::to_string(index) + " is not a case of this sweep");
      }
      if (!rows.emplace(index, line).second) {
        throw config::ConfigError(file_of(t), "",
                                  "case " + std::to_string(index) + " appears in two shards");
      }
    }
  }
  for (int i = 0; i < total; ++i) {
    if (rows.count(i) == 0) {
      std::string shards;
      for (std::size_t t = 0; t < tables.size(); ++t) shards += (t ? ", " : "") + file_of(t);
      throw config::ConfigError(shards, "", "case " + std::to_string(i) + " is missing");
    }
  }
  std::string out = header + "\n";
  for (const auto& [index, line] : rows) out += line + "\n";
  return out;
}

}  // namespace roadrig::sim
