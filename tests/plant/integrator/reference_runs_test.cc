// docs/model.md 12.3: the paper's baseline runs against the reference implementation, RK4 at 0.5 ms
// with analytic inputs (agreement class A): sample states of step, lc and pit, and the
// section-9 metrics of step, lc, dlc and pit.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "plant/integrator/simulate.h"
#include "scenario/cases.h"
#include "tests/support/reference_values.h"
#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

using testing::ParsePrinted;

plant::SimulationResult RunCase(const std::string& name) {
  const VehicleParams p = testing::PaperParams();
  const auto c = scenario::PaperCase(name, p.lf_m + p.lr_m);
  const Model m = testing::MakeModel(p, c->speed_mps);
  const scenario::ProfileInputs inputs(c->steering, c->road);
  plant::SimulationResult r = plant::Simulate(m, inputs, c->duration_s, {});
  EXPECT_TRUE(r.ok) << r.error;
  return r;
}

TEST(ReferenceRuns, SampleStatesOfModel12_3) {
  std::map<std::string, plant::SimulationResult> runs;
  for (const SampleRow& row : kSamples) {
    if (runs.count(row.scenario) == 0) runs[row.scenario] = RunCase(row.scenario);
    const plant::SimulationResult& run = runs[row.scenario];
    const auto index = static_cast<std::size_t>(std::lround(row.t / 0.01));
    ASSERT_LT(index, run.trace.size());
    const plant::TraceRow& got = run.trace[index];
    ASSERT_DOUBLE_EQ(got.t_s, row.t);
    for (int col = 0; col < 10; ++col) {
      double scale = 0.0;
      for (const plant::TraceRow& r : run.trace) scale = std::max(scale, std::abs(Signal(r, col)));
      const testing::Printed want = ParsePrinted(row.values[col]);
      // Class A: 1e-9 of the signal's scale (docs/model.md 10), plus the rounding of the print.
      EXPECT_NEAR(Signal(got, col), want.value, 1e-9 * scale + want.rounding)
          << row.scenario << " t = " << row.t << " column " << col;
    }
  }
}

TEST(ReferenceRuns, MetricsOfModel12_3) {
  for (const MetricsRow& row : kMetrics) {
    const plant::SimulationResult run = RunCase(row.scenario);
    const std::vector<double> got = MetricValues(run.metrics);
    // Every 0.5 ms step from 0 to T_end inclusive.
    const auto c = scenario::PaperCase(row.scenario, 2.8);
    EXPECT_EQ(run.metrics.samples, std::lround(c->duration_s / 0.5e-3) + 1);
    for (int i = 0; i < 11; ++i) {
      const testing::Printed want = ParsePrinted(row.values[i]);
      // The table is printed to 4-6 digits: its rounding is the tolerance (class A agrees to
      // 1e-9 of scale, far below it).
      EXPECT_NEAR(got[static_cast<std::size_t>(i)], want.value, want.rounding * 1.0000001)
          << row.scenario << " metric " << i;
    }
  }
}

}  // namespace
}  // namespace roadrig::plant
