#pragma once
// One scenario run in process (`roadrig run`): the inputs as the scenario says (analytic
// profiles, the sampled exchange contract, or the closed-loop driver), trace rows in the columns
// of Appendix B, and the summary.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "monitor/core/trace_format.h"
#include "plant/core/metrics.h"
#include "plant/integrator/simulate.h"
#include "scenario/scenario.h"

namespace roadrig::sim {

/// Sees every exchange-step sample the plant is given (sampled and closed-loop inputs): what
/// inputs.csv records.
using InputObserver = std::function<void(long long k, double t_k, const plant::InputSample&)>;

/// Runs `scenario` on `model` (MakeModel(scenario)). `on_row` sees every output row; with
/// keep_trace the rows are also returned. `on_input` (may be empty) sees every exchange sample;
/// analytic inputs have none. Throws plant::IntegratorError when the run cannot be set up (as
/// plant::Simulate and plant::SimulateSampled do); a failure while integrating is in the result.
plant::SimulationResult RunScenario(const scenario::Scenario& scenario, const plant::Model& model,
                                    const std::function<void(const plant::StepSample&)>& on_row,
                                    bool keep_trace = false, const InputObserver& on_input = {});

/// An exchange source that shows every sample of another to an observer.
class ObservedSource final : public plant::ExchangeSource {
 public:
  ObservedSource(plant::ExchangeSource& inner, const InputObserver& observer)
      : inner_(inner), observer_(observer) {}
  plant::InputSample Sample(long long k, double t_k, const plant::StateVector& latest) override {
    const plant::InputSample s = inner_.Sample(k, t_k, latest);
    if (observer_) observer_(k, t_k, s);
    return s;
  }

 private:
  plant::ExchangeSource& inner_;
  const InputObserver& observer_;
};

/// The values of one trace row (docs/model.md Appendix B) from an observed sample.
monitor::TraceValues TraceRowValues(const plant::StepSample& sample);

/// The section-9 metrics as (name with unit, value) pairs, in docs/model.md's order.
std::vector<std::pair<std::string, double>> MetricRows(const plant::Metrics& metrics);

/// summary.json of a run: the metrics with units in their names, the scenario as resolved, its
/// SHA-256 parameter hash, the code version, the seed, and (when given) the SHA-256 of trace.csv;
/// JSON with a 2-space indent and a final newline, numbers as nlohmann writes them (shortest
/// text that reads back as the same double; a metric that is not finite as null).
/// Deterministic: the same run gives the same bytes. `recording` (the monitor's record of what
/// arrived, with wall-clock latencies) is written as "recording" and `plant` (the distributed
/// plant's account of its clock and inputs) as "plant" when not null; `roadrig run` has none, so
/// the rest of the file is the same in both.
std::string SummaryJson(const scenario::Scenario& scenario, const plant::Metrics& metrics,
                        const std::string& trace_sha256,
                        const nlohmann::ordered_json* recording = nullptr,
                        const nlohmann::ordered_json* plant = nullptr);

/// The version of this build (project version and git description).
std::string CodeVersion();

}  // namespace roadrig::sim
