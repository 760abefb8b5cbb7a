// The exchange stepper (plant/integrator/stepper.h): a run stepped by hand is SimulateSampled bit
// for bit (it is the same loop, owned by the caller), misuse fails with a clear status, and time
// comes from the integer step.

#include "plant/integrator/stepper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "plant/integrator/cvode.h"
#include "plant/integrator/rk4.h"
#include "plant/integrator/simulate.h"
#include "scenario/cases.h"
#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

struct Case {
  Model model;
  scenario::ProfileInputs inputs;
  double duration_s;
};

Case MakeCase(const std::string& name, double duration_s) {
  const VehicleParams p = testing::PaperParams();
  const auto c = scenario::PaperCase(name, p.lf_m + p.lr_m);
  return {testing::MakeModel(p, c->speed_mps), scenario::ProfileInputs(c->steering, c->road),
          duration_s};
}

// Bit for bit: -0.0 differs from 0.0 and a NaN equals itself.
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

::testing::AssertionResult SameState(const StateVector& a, const StateVector& b) {
  for (int i = 0; i < kNumStates; ++i) {
    if (!SameBits(a[i], b[i])) {
      return ::testing::AssertionFailure()
             << "state " << i << ": " << a[i] << " vs " << b[i] << " (" << a[i] - b[i] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

void ExpectSameMetrics(const Metrics& a, const Metrics& b) {
  EXPECT_TRUE(SameBits(a.max_roll_deg, b.max_roll_deg));
  EXPECT_TRUE(SameBits(a.max_pitch_deg, b.max_pitch_deg));
  EXPECT_TRUE(SameBits(a.yaw_end_deg, b.yaw_end_deg));
  EXPECT_TRUE(SameBits(a.max_abs_yaw_deg, b.max_abs_yaw_deg));
  EXPECT_TRUE(SameBits(a.max_yaw_rate_deg_per_s, b.max_yaw_rate_deg_per_s));
  EXPECT_TRUE(SameBits(a.max_ay_m_per_s2, b.max_ay_m_per_s2));
  EXPECT_TRUE(SameBits(a.max_az_m_per_s2, b.max_az_m_per_s2));
  EXPECT_TRUE(SameBits(a.max_v_m_per_s, b.max_v_m_per_s));
  EXPECT_TRUE(SameBits(a.max_abs_y_m, b.max_abs_y_m));
  EXPECT_TRUE(SameBits(a.y_end_m, b.y_end_m));
  EXPECT_TRUE(SameBits(a.min_fz_n, b.min_fz_n));
  EXPECT_EQ(a.samples, b.samples);
}

// Open-loop profiles with a steering feedback on the state it is given (lateral deviation and
// yaw), so that a stepper which handed the source the wrong state would change the run.
class FeedbackSource final : public ExchangeSource {
 public:
  explicit FeedbackSource(const InputSource& profiles) : profiles_(profiles) {}
  InputSample Sample(long long k, double t_k, const StateVector& latest) override {
    InputSample s = profiles_.Sample(k, t_k, latest);
    s.delta_rad -= 0.02 * latest[kY] + 0.2 * latest[kPsi];
    return s;
  }

 private:
  ProfileSampler profiles_;
};

// Records x_k, the state that sample k + 1 is computed from (x_0 for samples 0 and 1).
class RecordingSource final : public ExchangeSource {
 public:
  explicit RecordingSource(ExchangeSource& inner) : inner_(inner) {}
  InputSample Sample(long long k, double t_k, const StateVector& latest) override {
    if (k >= 1) states.push_back(latest);
    return inner_.Sample(k, t_k, latest);
  }
  std::vector<StateVector> states;

 private:
  ExchangeSource& inner_;
};

SimulationOptions EveryGridPoint(IntegratorKind kind) {
  SimulationOptions options;
  options.integrator = kind;
  options.step_s = 0.5e-3;
  options.output_interval_s = options.step_s;  // a trace row at every grid point
  return options;
}

// For each integrator: the same samples, stepped by hand and through SimulateSampled.
void ExpectHandSteppedEqualsSimulateSampled(const std::string& name, double duration_s) {
  const Case c = MakeCase(name, duration_s);
  for (const IntegratorKind kind :
       {IntegratorKind::kRk4, IntegratorKind::kCvodeAdams, IntegratorKind::kCvodeBdf}) {
    SCOPED_TRACE(name + ", integrator " + std::to_string(static_cast<int>(kind)));
    const SimulationOptions options = EveryGridPoint(kind);
    const double exchange_step_s = 1e-3;

    FeedbackSource reference_source(c.inputs);
    RecordingSource recording(reference_source);
    const SimulationResult reference =
        SimulateSampled(c.model, recording, c.duration_s, exchange_step_s, options);
    ASSERT_TRUE(reference.ok) << reference.error;

    // The caller owns the sequence: samples k and k + 1, then the integration over [t_k, t_k+1].
    std::unique_ptr<ExchangeStepper> stepper =
        ExchangeStepper::Create(c.model, {options, exchange_step_s, c.duration_s});
    FeedbackSource source(c.inputs);
    ASSERT_EQ(stepper->Reset(StateVector::Zero()), StepStatus::kOk);
    std::vector<StateVector> states;
    InputSample next = source.Sample(0, stepper->time_s(0), stepper->state());
    for (long long k = 0; k < stepper->exchange_steps(); ++k) {
      ASSERT_EQ(stepper->step(), k);
      states.push_back(stepper->state());  // x_k, what a node publishes as step k
      const InputSample current = next;
      next = source.Sample(k + 1, stepper->time_s(k + 1), stepper->state());
      ASSERT_EQ(stepper->Advance(current, next), StepStatus::kOk) << stepper->error();
      ASSERT_EQ(stepper->status(), StepStatus::kOk);
    }
    const SimulationResult stepped = stepper->Finish();
    ASSERT_TRUE(stepped.ok) << stepped.error;
    EXPECT_EQ(stepper->status(), StepStatus::kOk);

    // All 19 states at every exchange step, the final state and the metrics.
    ASSERT_EQ(states.size(), recording.states.size());
    ASSERT_EQ(states.size(), static_cast<std::size_t>(std::lround(c.duration_s / 1e-3)));
    for (std::size_t k = 0; k < states.size(); ++k) {
      ASSERT_TRUE(SameState(states[k], recording.states[k])) << "exchange step " << k;
    }
    EXPECT_TRUE(SameState(stepped.final_state, reference.final_state));
    EXPECT_TRUE(SameState(stepper->state(), reference.final_state));
    ExpectSameMetrics(stepped.metrics, reference.metrics);
    EXPECT_EQ(stepped.metrics.samples, 2 * stepper->exchange_steps() + 1);
    // And every grid point in between (two per exchange step): state, time and inputs.
    ASSERT_EQ(stepped.trace.size(), reference.trace.size());
    ASSERT_EQ(stepped.trace.size(), static_cast<std::size_t>(stepped.metrics.samples));
    for (std::size_t n = 0; n < stepped.trace.size(); ++n) {
      const TraceRow& a = stepped.trace[n];
      const TraceRow& b = reference.trace[n];
      ASSERT_TRUE(SameBits(a.t_s, b.t_s)) << "row " << n;
      ASSERT_TRUE(SameState(a.x, b.x)) << "row " << n;
      ASSERT_TRUE(SameBits(a.inputs.delta_rad, b.inputs.delta_rad)) << "row " << n;
      ASSERT_TRUE(SameBits(a.outputs.ay, b.outputs.ay)) << "row " << n;
      for (int i = 0; i < kNumWheels; ++i) {
        ASSERT_TRUE(SameBits(a.inputs.u_m[i], b.inputs.u_m[i])) << "row " << n;
        ASSERT_TRUE(SameBits(a.outputs.fz_n[i], b.outputs.fz_n[i])) << "row " << n;
      }
    }
  }
}

TEST(ExchangeStepper, HandSteppedRunIsSimulateSampledBitForBit) {
  // Step steer with a feedback on the state (a ramp on the exchange grid), and the pothole (a
  // road that is not smooth between the samples).
  ExpectHandSteppedEqualsSimulateSampled("step", 2.0);
  ExpectHandSteppedEqualsSimulateSampled("pit", 1.0);
}

// Takes the metrics at every grid point it is shown.
class MetricsObserver final : public StepObserver {
 public:
  void OnSample(const StepSample& s) override { metrics.Add(s.x, s.outputs); }
  MetricsAccumulator metrics;
};

TEST(ExchangeStepper, IsTheIntegratorOnExchangeInputs) {
  // Independent of SimulateSampled (which is a loop over the stepper): the stepper gives what
  // an integrator driven directly on ExchangeInputs over each [t_k, t_k+1] gives, bit for bit.
  const Case c = MakeCase("pit", 1.0);
  for (const IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kCvodeAdams}) {
    SCOPED_TRACE(static_cast<int>(kind));
    SimulationOptions options = EveryGridPoint(kind);
    options.keep_trace = false;
    ExchangeInputs exchange;
    CvodeOptions cv = options.cvode;
    cv.grid_step_s = options.step_s;
    std::unique_ptr<Integrator> direct;
    if (kind == IntegratorKind::kRk4) {
      direct = std::make_unique<Rk4Integrator>(c.model, exchange, options.step_s);
    } else {
      direct = std::make_unique<CvodeIntegrator>(c.model, exchange, cv);
    }
    std::unique_ptr<ExchangeStepper> stepper =
        ExchangeStepper::Create(c.model, {options, 1e-3, c.duration_s});
    ProfileSampler source(c.inputs);
    MetricsObserver observer;
    ASSERT_EQ(direct->Reset(StateVector::Zero()), StepStatus::kOk);
    ASSERT_EQ(stepper->Reset(StateVector::Zero()), StepStatus::kOk);
    for (long long k = 0; k < stepper->exchange_steps(); ++k) {
      const double t_k = 1e-3 * static_cast<double>(k);
      const InputSample a = source.Sample(k, stepper->time_s(k), stepper->state());
      const InputSample b = source.Sample(k + 1, stepper->time_s(k + 1), stepper->state());
      exchange.SetInterval(GridTime(2 * k, 0.5e-3), GridTime(2 * k + 2, 0.5e-3), a, b);
      ASSERT_EQ(direct->AdvanceTo(2 * k + 2, &observer), StepStatus::kOk) << direct->error();
      ASSERT_EQ(stepper->Advance(a, b), StepStatus::kOk) << stepper->error();
      ASSERT_TRUE(SameState(stepper->state(), direct->state())) << "t = " << t_k;
    }
    direct->Observe(&observer);
    const SimulationResult r = stepper->Finish();
    ASSERT_TRUE(r.ok) << r.error;
    ExpectSameMetrics(r.metrics, observer.metrics.metrics());
  }
}

TEST(ExchangeStepper, SecondRunAfterResetRepeatsTheFirst) {
  const Case c = MakeCase("lc", 1.0);
  for (const IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kCvodeAdams}) {
    std::unique_ptr<ExchangeStepper> stepper =
        ExchangeStepper::Create(c.model, {EveryGridPoint(kind), 1e-3, c.duration_s});
    ProfileSampler source(c.inputs);
    SimulationResult runs[2];
    for (SimulationResult& run : runs) {
      ASSERT_EQ(stepper->Reset(StateVector::Zero()), StepStatus::kOk);
      for (long long k = 0; k < stepper->exchange_steps(); ++k) {
        ASSERT_EQ(stepper->Advance(source.Sample(k, stepper->time_s(k), stepper->state()),
                                   source.Sample(k + 1, stepper->time_s(k + 1), stepper->state())),
                  StepStatus::kOk);
      }
      run = stepper->Finish();
      ASSERT_TRUE(run.ok) << run.error;
    }
    EXPECT_TRUE(SameState(runs[0].final_state, runs[1].final_state));
    ExpectSameMetrics(runs[0].metrics, runs[1].metrics);
    EXPECT_EQ(runs[0].trace.size(), runs[1].trace.size());  // no rows carried over
  }
}

TEST(ExchangeStepper, AdvanceOutsideARunFailsWithAClearStatus) {
  const Case c = MakeCase("step", 0.01);
  std::unique_ptr<ExchangeStepper> stepper =
      ExchangeStepper::Create(c.model, {EveryGridPoint(IntegratorKind::kRk4), 1e-3, c.duration_s});
  const InputSample zero;
  EXPECT_EQ(stepper->exchange_steps(), 10);

  // Before Reset.
  EXPECT_EQ(stepper->Advance(zero, zero), StepStatus::kNotReset);
  EXPECT_NE(stepper->error().find("Reset"), std::string_view::npos) << stepper->error();
  SimulationResult early = stepper->Finish();
  EXPECT_FALSE(early.ok);
  EXPECT_EQ(stepper->status(), StepStatus::kNotReset);
  EXPECT_FALSE(early.error.empty());

  // Through the last step, then one more.
  ASSERT_EQ(stepper->Reset(StateVector::Zero()), StepStatus::kOk);
  EXPECT_TRUE(stepper->error().empty());
  for (long long k = 0; k < 10; ++k) ASSERT_EQ(stepper->Advance(zero, zero), StepStatus::kOk);
  EXPECT_EQ(stepper->step(), 10);
  const StateVector at_end = stepper->state();
  EXPECT_EQ(stepper->Advance(zero, zero), StepStatus::kPastEnd);
  EXPECT_NE(stepper->error().find("last exchange step"), std::string_view::npos)
      << stepper->error();
  EXPECT_EQ(stepper->step(), 10);  // nothing moved
  EXPECT_TRUE(SameState(stepper->state(), at_end));
  const SimulationResult done = stepper->Finish();
  EXPECT_TRUE(done.ok) << done.error;
  EXPECT_EQ(done.metrics.samples, 21);  // the failed Advance observed nothing

  // After Finish the run is over.
  EXPECT_EQ(stepper->Advance(zero, zero), StepStatus::kNotReset);
  EXPECT_FALSE(stepper->Finish().ok);

  // Finish before the last step ends the run early, keeping the rows so far.
  ASSERT_EQ(stepper->Reset(StateVector::Zero()), StepStatus::kOk);
  for (long long k = 0; k < 4; ++k) ASSERT_EQ(stepper->Advance(zero, zero), StepStatus::kOk);
  const SimulationResult cut = stepper->Finish();
  EXPECT_FALSE(cut.ok);
  EXPECT_EQ(stepper->status(), StepStatus::kNotAtEnd);
  EXPECT_FALSE(cut.error.empty());
  EXPECT_EQ(cut.trace.size(), 8u);  // grid points 0..7; t_4 itself is not observed
}

TEST(ExchangeStepper, IntegratorFailureEndsTheRunWithItsMessage) {
  const Case c = MakeCase("step", 0.01);
  std::unique_ptr<ExchangeStepper> stepper =
      ExchangeStepper::Create(c.model, {EveryGridPoint(IntegratorKind::kRk4), 1e-3, c.duration_s});
  StateVector x0 = StateVector::Zero();
  x0[kV] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(stepper->Reset(x0), StepStatus::kOk);
  const InputSample zero;
  EXPECT_EQ(stepper->Advance(zero, zero), StepStatus::kIntegratorFailed);
  EXPECT_NE(stepper->error().find("not finite"), std::string_view::npos) << stepper->error();
  EXPECT_EQ(stepper->step(), 0);
  // The failure sticks until Reset, with the same message.
  EXPECT_EQ(stepper->Advance(zero, zero), StepStatus::kIntegratorFailed);
  EXPECT_NE(stepper->error().find("not finite"), std::string_view::npos) << stepper->error();
  const SimulationResult r = stepper->Finish();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("not finite"), std::string::npos) << r.error;
  ASSERT_EQ(stepper->Reset(StateVector::Zero()), StepStatus::kOk);
  EXPECT_EQ(stepper->Advance(zero, zero), StepStatus::kOk) << stepper->error();
}

TEST(ExchangeStepper, TimeComesFromTheIntegerStep) {
  const Case c = MakeCase("step", 6.0);
  SimulationOptions options = EveryGridPoint(IntegratorKind::kRk4);
  options.keep_trace = false;
  std::unique_ptr<ExchangeStepper> stepper =
      ExchangeStepper::Create(c.model, {options, 1e-3, c.duration_s});
  ASSERT_EQ(stepper->exchange_steps(), 6000);
  // t_k = (2k) h on the grid h = 0.5 ms: what the integrator and the trace use.
  double accumulated = 0.0;
  long long drifted = 0;
  for (long long k = 0; k <= stepper->exchange_steps(); ++k) {
    ASSERT_TRUE(SameBits(stepper->time_s(k), GridTime(2 * k, 0.5e-3))) << "k = " << k;
    if (!SameBits(accumulated, stepper->time_s(k))) ++drifted;
    accumulated += 1e-3;
  }
  // A floating-point accumulator would not give these times: the check above is not vacuous.
  EXPECT_GT(drifted, 0);
  EXPECT_EQ(stepper->time_s(stepper->exchange_steps()), 6.0);

  // And the observed grid points carry those times, stepping by hand.
  options.keep_trace = true;
  options.output_interval_s = 1e-3;  // a row per exchange step
  std::unique_ptr<ExchangeStepper> traced = ExchangeStepper::Create(c.model, {options, 1e-3, 0.5});
  ProfileSampler source(c.inputs);
  ASSERT_EQ(traced->Reset(StateVector::Zero()), StepStatus::kOk);
  while (traced->step() < traced->exchange_steps()) {
    const long long k = traced->step();
    ASSERT_EQ(traced->Advance(source.Sample(k, traced->time_s(k), traced->state()),
                              source.Sample(k + 1, traced->time_s(k + 1), traced->state())),
              StepStatus::kOk);
    EXPECT_EQ(traced->step(), k + 1);
  }
  const SimulationResult r = traced->Finish();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trace.size(), 501u);
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    EXPECT_TRUE(SameBits(r.trace[k].t_s, traced->time_s(static_cast<long long>(k)))) << k;
  }
}

TEST(ExchangeStepper, CreateRefusesGridsThatDoNotFit) {
  const Case c = MakeCase("step", 1.0);
  const SimulationOptions options = EveryGridPoint(IntegratorKind::kRk4);
  // The reason of the IntegratorError that Create throws for `config`.
  const auto refusal = [&](const ExchangeStepperConfig& config) -> std::string {
    try {
      ExchangeStepper::Create(c.model, config);
    } catch (const IntegratorError& e) {
      return e.what();
    }
    return "(not refused)";
  };
  EXPECT_EQ(refusal({options, 0.75e-3, 1.0}),
            "exchange step is not a whole number of integration steps");
  EXPECT_EQ(refusal({options, 1e-3, 1.0005}), "duration is not a whole number of exchange steps");
  SimulationOptions rows = options;
  rows.output_interval_s = 0.3e-3;
  EXPECT_EQ(refusal({rows, 1e-3, 1.0}), "output interval is not a whole number of steps");
  EXPECT_NE(ExchangeStepper::Create(c.model, {options, 1e-3, 1.0}), nullptr);
}

}  // namespace
}  // namespace roadrig::plant
