#pragma once
// One scenario run in process (`roadrig run`): the inputs as the scenario says (analytic
// profiles, the sampled exchange contract, or the closed-loop driver), trace rows in the columns
// of Appendix B, and the summary.

#include <functional>
#include <string>

#include "monitor/core/trace_writer.h"
#include "plant/core/metrics.h"
#include "plant/integrator/simulate.h"
#include "runner/scenario.h"

namespace roadrig::runner {

/// Runs `scenario` on `model` (MakeModel(scenario)). `on_row` sees every output row; with
/// keep_trace the rows are also returned.
plant::SimulationResult RunScenario(const Scenario& scenario, const plant::Model& model,
                                    const std::function<void(const plant::StepSample&)>& on_row,
                                    bool keep_trace = false);

/// The values of one trace row (MODEL.md Appendix B) from an observed sample.
monitor::TraceValues TraceRowValues(const plant::StepSample& sample);

/// The section-9 metrics as (name with unit, value) pairs, in MODEL.md's order.
std::vector<std::pair<std::string, double>> MetricRows(const plant::Metrics& metrics);

/// summary.json of a run: the metrics with units in their names, the scenario as resolved, its
/// SHA-256 parameter hash, the code version, the seed, and (when given) the SHA-256 of trace.csv.
/// Deterministic: the same run gives the same bytes.
std::string SummaryJson(const Scenario& scenario, const plant::Metrics& metrics,
                        const std::string& trace_sha256);

/// SHA-256 of a file's bytes, hex; empty when it cannot be read.
std::string Sha256OfFile(const std::string& path);

/// The version of this build (project version and git description).
std::string CodeVersion();

}  // namespace roadrig::runner
