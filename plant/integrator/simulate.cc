#include "plant/integrator/simulate.h"

#include <cmath>
#include <memory>

#include "plant/integrator/run_support.h"
#include "plant/integrator/stepper.h"

namespace roadrig::plant {

long long WholeSteps(double span_s, double step_s) {
  if (!(step_s > 0.0) || !(span_s >= 0.0)) return -1;
  const double ratio = span_s / step_s;
  const double rounded = std::round(ratio);
  if (std::abs(ratio - rounded) > 1e-9 * std::max(1.0, ratio)) return -1;
  return static_cast<long long>(rounded);
}

SimulationResult Simulate(const plant::Model& model, const plant::InputSource& inputs,
                          double duration_s, const SimulationOptions& options,
                          const plant::StateVector& x0) {
  const long long steps = WholeSteps(duration_s, options.step_s);
  const long long stride = WholeSteps(options.output_interval_s, options.step_s);
  if (steps < 0) throw IntegratorError("duration is not a whole number of steps");
  if (stride <= 0) throw IntegratorError("output interval is not a whole number of steps");
  const std::unique_ptr<plant::Integrator> integrator =
      internal::MakeIntegrator(model, inputs, options);
  SimulationResult result;
  if (options.keep_trace) result.trace.reserve(static_cast<std::size_t>(steps / stride + 1));
  internal::RunObserver observer(stride, options, &result.trace);
  if (integrator->Reset(x0) != StepStatus::kOk ||
      integrator->AdvanceTo(steps, &observer) != StepStatus::kOk) {
    result.error = integrator->error();
    return result;
  }
  integrator->Observe(&observer);
  result.metrics = observer.metrics();
  result.final_state = integrator->state();
  result.ok = true;
  return result;
}

plant::InputSample ProfileSampler::Sample(long long /*k*/, double t_k,
                                          const plant::StateVector& /*state*/) {
  plant::InputSample in;
  profiles_.Evaluate(t_k, &in);
  return in;
}

SimulationResult SimulateSampled(const plant::Model& model, ExchangeSource& source,
                                 double duration_s, double exchange_step_s,
                                 const SimulationOptions& options, const plant::StateVector& x0) {
  const std::unique_ptr<ExchangeStepper> stepper =
      ExchangeStepper::Create(model, {options, exchange_step_s, duration_s});
  if (stepper->Reset(x0) != StepStatus::kOk) {
    SimulationResult result;
    result.error = stepper->error();
    return result;
  }
  // Communicate, then compute: the samples of both ends of [t_k, t_k+1] (sample k + 1 given the
  // state x_k just reached), then the integration over it.
  plant::InputSample next = source.Sample(0, stepper->time_s(0), x0);
  while (stepper->step() < stepper->exchange_steps()) {
    const long long k = stepper->step();
    const plant::InputSample current = next;
    next = source.Sample(k + 1, stepper->time_s(k + 1), stepper->state());
    if (stepper->Advance(current, next) != StepStatus::kOk) break;
  }
  return stepper->Finish();
}

SimulationResult SimulateSampled(const plant::Model& model, const plant::InputSource& profiles,
                                 double duration_s, double exchange_step_s,
                                 const SimulationOptions& options, const plant::StateVector& x0) {
  ProfileSampler sampler(profiles);
  return SimulateSampled(model, sampler, duration_s, exchange_step_s, options, x0);
}

}  // namespace roadrig::plant
