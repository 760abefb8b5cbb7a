#include "plant/integrator/simulate.h"

#include <cmath>
#include <memory>

#include "plant/integrator/run_support.h"

namespace roadrig::plant {

namespace {

// Runs `advance` (which drives the integrator to `steps`) with the metrics and trace observer.
template <class Advance>
SimulationResult Run(const plant::Model& model, const plant::InputSource& inputs, double duration_s,
                     const SimulationOptions& options, const plant::StateVector& x0,
                     Advance advance) {
  SimulationResult result;
  const long long steps = WholeSteps(duration_s, options.step_s);
  const long long stride = WholeSteps(options.output_interval_s, options.step_s);
  if (steps < 0) {
    result.error = "duration is not a whole number of steps";
    return result;
  }
  if (stride <= 0) {
    result.error = "output interval is not a whole number of steps";
    return result;
  }
  std::unique_ptr<plant::Integrator> integrator =
      internal::MakeIntegrator(model, inputs, options, &result.error);
  if (!integrator) return result;
  if (options.keep_trace) result.trace.reserve(static_cast<std::size_t>(steps / stride + 1));
  internal::RunObserver observer(stride, options, &result.trace);
  if (!integrator->Reset(x0) || !advance(*integrator, steps, &observer)) {
    result.error = integrator->error();
    return result;
  }
  integrator->Observe(&observer);
  result.metrics = observer.metrics();
  result.final_state = integrator->state();
  result.ok = true;
  return result;
}

}  // namespace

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
  return Run(model, inputs, duration_s, options, x0,
             [](plant::Integrator& integrator, long long steps, plant::StepObserver* observer) {
               return integrator.AdvanceTo(steps, observer);
             });
}

plant::InputSample ProfileSampler::Sample(long long /*k*/, double t_k,
                                          const plant::StateVector& /*state*/) {
  plant::Inputs in;
  profiles_.Evaluate(t_k, &in);
  return plant::InputSample{in.delta_rad, in.u_m, in.ud_m_per_s};
}

SimulationResult SimulateSampled(const plant::Model& model, ExchangeSource& source,
                                 double duration_s, double exchange_step_s,
                                 const SimulationOptions& options, const plant::StateVector& x0) {
  const long long per_exchange = WholeSteps(exchange_step_s, options.step_s);
  const long long exchanges = WholeSteps(duration_s, exchange_step_s);
  if (per_exchange <= 0 || exchanges < 0) {
    SimulationResult result;
    result.error = per_exchange <= 0 ? "exchange step is not a whole number of integration steps"
                                     : "duration is not a whole number of exchange steps";
    return result;
  }
  plant::ExchangeInputs exchange;
  auto time_of = [&](long long k) { return plant::GridTime(k * per_exchange, options.step_s); };
  return Run(model, exchange, duration_s, options, x0,
             [&](plant::Integrator& integrator, long long steps, plant::StepObserver* observer) {
               // Communicate, then compute: the samples of both ends of [t_k, t_k+1], then the
               // integration over it.
               plant::InputSample next = source.Sample(0, time_of(0), x0);
               for (long long k = 0; k * per_exchange < steps; ++k) {
                 const plant::InputSample current = next;
                 next = source.Sample(k + 1, time_of(k + 1), integrator.state());
                 if (!source.ok()) return false;
                 exchange.SetInterval(time_of(k), time_of(k + 1), current, next);
                 if (!integrator.AdvanceTo((k + 1) * per_exchange, observer)) return false;
               }
               return true;
             });
}

SimulationResult SimulateSampled(const plant::Model& model, const plant::InputSource& profiles,
                                 double duration_s, double exchange_step_s,
                                 const SimulationOptions& options, const plant::StateVector& x0) {
  ProfileSampler sampler(profiles);
  return SimulateSampled(model, sampler, duration_s, exchange_step_s, options, x0);
}

}  // namespace roadrig::plant
