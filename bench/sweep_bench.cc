// The whole paper sweep of docs/model.md 12.2 (5 sweeps x 5 values x 3 scenarios = 75 runs) with
// one and with two threads: wall time, runs per second, and (from the two in the same run) the
// parallel efficiency t(1 job) / (2 t(2 jobs)).

#include <benchmark/benchmark.h>

#include <string>

#include "sim/sweep.h"

namespace roadrig {
namespace {

void BM_PaperSweep(benchmark::State& state) {
  const sim::SweepFile sweep =
      sim::LoadSweep(std::string(ROADRIG_SOURCE_DIR) + "/scenarios/sweeps/paper.yaml");
  const std::vector<sim::SweepCase> cases = sim::EnumerateCases(sweep);
  const int jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const std::vector<sim::CaseResult> results = sim::RunCases(cases, jobs);
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["runs_per_s"] = benchmark::Counter(
      static_cast<double>(cases.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperSweep)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace roadrig

BENCHMARK_MAIN();
