#pragma once
// Internal to plant/integrator: the parts that Simulate and ExchangeStepper share (the integrator
// named by SimulationOptions, and the observer that takes the metrics and the trace rows). Not
// part of the public surface.

#include <functional>
#include <memory>
#include <vector>

#include "plant/core/metrics.h"
#include "plant/integrator/integrator.h"
#include "plant/integrator/simulate.h"

namespace roadrig::plant::internal {

/// Takes the section-9 metrics at every grid point and a trace row every `stride` grid points
/// (kept in `rows` and/or shown to options.on_row). Real-time safe when `rows` has room for every
/// row and on_row is.
class RunObserver final : public StepObserver {
 public:
  /// `options` and `rows` must outlive the observer.
  RunObserver(long long stride, const SimulationOptions& options, std::vector<TraceRow>* rows)
      : stride_(stride), keep_(options.keep_trace), on_row_(options.on_row), rows_(rows) {}
  void OnSample(const StepSample& s) override {
    metrics_.Add(s.x, s.outputs);
    if (s.index % stride_ != 0) return;
    if (keep_) rows_->push_back({s.t_s, s.x, s.inputs, s.outputs});
    if (on_row_) on_row_(s);
  }
  bool NeedsSlipAngles(std::int64_t index) const override {
    return (keep_ || on_row_) && index % stride_ == 0;
  }
  Metrics metrics() const { return metrics_.metrics(); }

 private:
  long long stride_;
  bool keep_;
  const std::function<void(const StepSample&)>& on_row_;
  std::vector<TraceRow>* rows_;
  MetricsAccumulator metrics_;
};

/// The integrator that `options` names, on grid options.step_s, bound to `model` and `inputs`
/// (both must outlive it). Throws IntegratorError when it cannot be built.
std::unique_ptr<Integrator> MakeIntegrator(const Model& model, const InputSource& inputs,
                                           const SimulationOptions& options);

}  // namespace roadrig::plant::internal
