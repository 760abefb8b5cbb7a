// Speed of the plant: one RHS call, one RK4 step, and the 6 s step-steer run of docs/model.md 12.1
// with RK4 at 0.5 ms and with CVODE, as real-time factors (simulated seconds per wall second).
// All figures of one run come from the same process, so their ratios are comparable even on a
// noisy shared machine: compare RK4 against CVODE and a step against its four RHS calls.

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "plant/config/vehicle_params.h"
#include "plant/core/metrics.h"
#include "plant/integrator/rk4.h"
#include "plant/integrator/simulate.h"
#include "scenario/cases.h"

namespace roadrig {
namespace {

struct Fixture {
  plant::VehicleParams params = plant::LoadVehicleParams(std::string(ROADRIG_SOURCE_DIR) +
                                                         "/scenarios/vehicles/paper_table1.yaml");
  scenario::CaseDefinition step = *scenario::PaperCase("step", params.lf_m + params.lr_m);
  plant::Model model = *plant::Model::Create(params, step.speed_mps, nullptr);
  scenario::ProfileInputs inputs{step.steering, step.road};
  // A state in the middle of the manoeuvre (t = 2 s), so that every tyre is loaded and slipping.
  plant::StateVector mid_state = [this] {
    plant::Rk4Integrator rk4(model, inputs, 0.5e-3);
    rk4.Reset(plant::StateVector::Zero());
    rk4.AdvanceTo(4000, nullptr);
    return rk4.state();
  }();
};

const Fixture& Get() {
  static const Fixture fixture;
  return fixture;
}

class MetricsObserver final : public plant::StepObserver {
 public:
  void OnSample(const plant::StepSample& s) override { metrics.Add(s.x, s.outputs); }
  bool NeedsSlipAngles(std::int64_t /*index*/) const override { return false; }
  plant::MetricsAccumulator metrics;
};

// Baseline of the same run: one libm sincos call, the costliest library call of the RHS (two per
// evaluation). RHS time over this time is a machine-load-independent figure.
void BM_Baseline_Sincos(benchmark::State& state) {
  double angle = 0.3;
  for (auto _ : state) {
    double s = 0.0, c = 0.0;
    ::sincos(angle, &s, &c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
    angle += 1e-9;
  }
}
BENCHMARK(BM_Baseline_Sincos);

void BM_Rhs(benchmark::State& state) {
  const Fixture& f = Get();
  plant::Inputs in;
  f.inputs.Evaluate(2.0, &in);
  plant::StateVector xdot;
  for (auto _ : state) {
    plant::CalcTimeDerivatives(f.model, f.mid_state, in, &xdot);
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_Rhs);

void BM_RhsWithOutputs(benchmark::State& state) {
  const Fixture& f = Get();
  plant::Inputs in;
  f.inputs.Evaluate(2.0, &in);
  plant::StateVector xdot;
  plant::Outputs out;
  for (auto _ : state) {
    plant::CalcTimeDerivativesAndOutputs(f.model, f.mid_state, in, &xdot, &out);
    benchmark::DoNotOptimize(xdot);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_RhsWithOutputs);

void BM_Rk4Step(benchmark::State& state) {
  const Fixture& f = Get();
  plant::Rk4Integrator rk4(f.model, f.inputs, 0.5e-3);
  MetricsObserver observer;
  rk4.Reset(f.mid_state);
  for (auto _ : state) {
    rk4.Step(&observer);
    if (rk4.index() > 8000) {  // stay inside the 6 s manoeuvre
      state.PauseTiming();
      rk4.Reset(f.mid_state);
      state.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(observer.metrics.metrics());
}
BENCHMARK(BM_Rk4Step);

void RunStepSteer(benchmark::State& state, plant::IntegratorKind kind) {
  const Fixture& f = Get();
  plant::SimulationOptions options;
  options.integrator = kind;
  options.keep_trace = false;
  for (auto _ : state) {
    const plant::SimulationResult r =
        plant::Simulate(f.model, f.inputs, f.step.duration_s, options);
    if (!r.ok) state.SkipWithError(r.error.c_str());
    benchmark::DoNotOptimize(r.metrics);
  }
  // Simulated seconds per wall second.
  state.counters["real_time_factor"] = benchmark::Counter(
      f.step.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_StepSteer6s_Rk4_0p5ms(benchmark::State& state) {
  RunStepSteer(state, plant::IntegratorKind::kRk4);
}
BENCHMARK(BM_StepSteer6s_Rk4_0p5ms)->Unit(benchmark::kMillisecond);

void BM_StepSteer6s_CvodeAdams(benchmark::State& state) {
  RunStepSteer(state, plant::IntegratorKind::kCvodeAdams);
}
BENCHMARK(BM_StepSteer6s_CvodeAdams)->Unit(benchmark::kMillisecond);

void BM_StepSteer6s_CvodeBdf(benchmark::State& state) {
  RunStepSteer(state, plant::IntegratorKind::kCvodeBdf);
}
BENCHMARK(BM_StepSteer6s_CvodeBdf)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace roadrig

BENCHMARK_MAIN();
