// A plant step allocates nothing (docs/architecture.md: "one test asserts a step makes no heap
// allocation"). The global operator new of this binary counts the allocations made while a step
// runs.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <functional>
#include <memory>
#include <new>
#include <string>

#include "plant/core/metrics.h"
#include "plant/integrator/rk4.h"
#include "plant/integrator/stepper.h"
#include "scenario/cases.h"
#include "tests/support/test_support.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
int* volatile g_sink = nullptr;  // keeps the probe allocation from being optimized away
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;  // NOLINT
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }               // NOLINT
void operator delete(void* p, std::size_t) noexcept { std::free(p); }  // NOLINT

namespace roadrig::plant {
namespace {

class MetricsObserver final : public StepObserver {
 public:
  void OnSample(const StepSample& s) override { metrics.Add(s.x, s.outputs); }
  MetricsAccumulator metrics;
};

long CountAllocations(const std::function<void()>& work) {
  g_allocations = 0;
  g_counting = true;
  work();
  g_counting = false;
  return g_allocations.load();
}

TEST(Allocation, CountingWorks) {
  // The counter sees an allocation when there is one: the check below cannot pass vacuously.
  EXPECT_GE(CountAllocations([] {
              g_sink = new int(3);
              delete g_sink;
            }),
            1);
}

TEST(Allocation, PlantStepsAllocateNothing) {
  const VehicleParams p = testing::PaperParams();
  for (const std::string name : {"step", "pit"}) {
    const auto c = scenario::PaperCase(name, p.lf_m + p.lr_m);
    const Model m = testing::MakeModel(p, c->speed_mps);
    const scenario::ProfileInputs inputs(c->steering, c->road);
    Rk4Integrator rk4(m, inputs, 0.5e-3);
    rk4.Reset(StateVector::Zero());
    MetricsObserver observer;
    StateVector xdot;
    Outputs out;
    Inputs in;
    const long count = CountAllocations([&] {
      ASSERT_EQ(rk4.AdvanceTo(4000, &observer), StepStatus::kOk);  // 2 s, through the input changes
      inputs.Evaluate(1.0, &in);
      CalcTimeDerivatives(m, rk4.state(), in, &xdot);
      CalcOutputs(m, rk4.state(), in, &out);
    });
    EXPECT_EQ(count, 0) << name;
    EXPECT_EQ(observer.metrics.metrics().samples, 4000);
  }
}

TEST(Allocation, ExchangeStepsAllocateNothing) {
  // The stepper with RK4, keeping every trace row: Reset reserves them, so that neither Advance
  // nor Finish allocates (the node loop's compute phase).
  const VehicleParams p = testing::PaperParams();
  const auto c = scenario::PaperCase("pit", p.lf_m + p.lr_m);
  const Model m = testing::MakeModel(p, c->speed_mps);
  const scenario::ProfileInputs inputs(c->steering, c->road);
  ExchangeStepperConfig config;
  config.options.step_s = 0.5e-3;
  config.options.output_interval_s = 0.5e-3;  // a row at every step: the most pushes
  config.exchange_step_s = 1e-3;
  config.duration_s = 2.0;  // through the pothole
  const std::unique_ptr<ExchangeStepper> stepper = ExchangeStepper::Create(m, config);
  ASSERT_EQ(stepper->Reset(StateVector::Zero()), StepStatus::kOk);
  ProfileSampler source(inputs);
  SimulationResult result;
  const long count = CountAllocations([&] {
    InputSample next = source.Sample(0, stepper->time_s(0), stepper->state());
    while (stepper->step() < stepper->exchange_steps()) {
      const long long k = stepper->step();
      const InputSample current = next;
      next = source.Sample(k + 1, stepper->time_s(k + 1), stepper->state());
      if (stepper->Advance(current, next) != StepStatus::kOk) break;
    }
    result = stepper->Finish();
  });
  EXPECT_EQ(count, 0);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_EQ(stepper->step(), 2000);
  EXPECT_EQ(result.metrics.samples, 4001);
  EXPECT_EQ(result.trace.size(), 4001u);
}

}  // namespace
}  // namespace roadrig::plant
