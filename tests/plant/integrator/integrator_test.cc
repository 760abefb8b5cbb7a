// docs/model.md 10: RK4 convergence order, CVODE against RK4 within agreement class B, the exchange
// contract (class C) and the integrators' promises (no evaluation past the target, failures
// reported).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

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

Case MakeCase(const std::string& name) {
  const VehicleParams p = testing::PaperParams();
  const auto c = scenario::PaperCase(name, p.lf_m + p.lr_m);
  return {testing::MakeModel(p, c->speed_mps), scenario::ProfileInputs(c->steering, c->road),
          c->duration_s};
}

TEST(Rk4, FourthOrderConvergence) {
  // A smooth problem: the free ride and yaw vibration of the damped vehicle at 20 m/s from a
  // disturbed state, lateral tyre forces off. (With them on, the |abar| term of the Calspan curve
  // makes the RHS only C1 where a slip angle changes sign, and a step containing such a point
  // loses an order: the step and lane-change runs show ratios of 9 to 19.)
  VehicleParams p = testing::PaperParams();
  p.tyre.mu0 = 0.0;
  p.tyre.cgam_per_rad = 0.0;
  const Model m = testing::MakeModel(p, 20.0);
  const scenario::ProfileInputs none{scenario::NoSteer{}, scenario::SmoothRoad{}};
  StateVector x0 = StateVector::Zero();
  x0[kZ] = 0.02;
  x0[kPhi] = 0.02;
  x0[kZ1] = -0.01;
  x0[kGam] = 0.01;
  x0[kV] = 0.3;
  x0[kR] = 0.1;
  auto final_state = [&](double h) {
    Rk4Integrator rk4(m, none, h);
    rk4.Reset(x0);
    EXPECT_EQ(rk4.AdvanceTo(std::lround(2.0 / h), nullptr), StepStatus::kOk);
    return rk4.state();
  };
  const StateVector reference = final_state(0.125e-3);
  const double e4 = (final_state(8e-3) - reference).cwiseAbs().maxCoeff();
  const double e2 = (final_state(4e-3) - reference).cwiseAbs().maxCoeff();
  const double e1 = (final_state(2e-3) - reference).cwiseAbs().maxCoeff();
  // Halving h divides the error by 2^4 = 16; 14 to 18 allows for the higher-order terms.
  RecordProperty("ratios", std::to_string(e4 / e2) + " " + std::to_string(e2 / e1));
  EXPECT_NEAR(e4 / e2, 16.0, 2.0) << e4 << " " << e2;
  EXPECT_NEAR(e2 / e1, 16.0, 2.0) << e2 << " " << e1;
}

// Per-column scale-relative deviation between two traces on the same grid.
struct Deviation {
  double positions = 0.0;     // Y, z, phi, theta, psi, z1, z2, z3, gam, X
  double body_rates = 0.0;    // v, zd, phid, thetad, r
  double wheel_rates = 0.0;   // z1d, z2d, z3d, gamd
  double loads_forces = 0.0;  // Fz, Fy, a_y, a_z
};

Deviation Compare(const plant::SimulationResult& a, const plant::SimulationResult& ref) {
  EXPECT_EQ(a.trace.size(), ref.trace.size());
  Deviation d;
  auto column = [&](auto get, double* worst) {
    double scale = 0.0;
    for (const auto& row : ref.trace) scale = std::max(scale, std::abs(get(row)));
    if (scale == 0.0) return;
    for (std::size_t i = 0; i < ref.trace.size() && i < a.trace.size(); ++i) {
      *worst = std::max(*worst, std::abs(get(a.trace[i]) - get(ref.trace[i])) / scale);
    }
  };
  for (const int s : {kY, kZ, kPhi, kTheta, kPsi, kZ1, kZ2, kZ3, kGam, kX}) {
    column([s](const plant::TraceRow& r) { return r.x[s]; }, &d.positions);
  }
  for (const int s : {kV, kZd, kPhid, kThetad, kR}) {
    column([s](const plant::TraceRow& r) { return r.x[s]; }, &d.body_rates);
  }
  for (const int s : {kZ1d, kZ2d, kZ3d, kGamd}) {
    column([s](const plant::TraceRow& r) { return r.x[s]; }, &d.wheel_rates);
  }
  for (int i = 0; i < kNumWheels; ++i) {
    column([i](const plant::TraceRow& r) { return r.outputs.fz_n[i]; }, &d.loads_forces);
    column([i](const plant::TraceRow& r) { return r.outputs.fy_n[i]; }, &d.loads_forces);
  }
  column([](const plant::TraceRow& r) { return r.outputs.ay; }, &d.loads_forces);
  column([](const plant::TraceRow& r) { return r.outputs.az; }, &d.loads_forces);
  return d;
}

class CvodeClassB
    : public ::testing::TestWithParam<std::tuple<std::string, plant::IntegratorKind>> {};

TEST_P(CvodeClassB, AgreesWithRk4) {
  const auto& [name, kind] = GetParam();
  const Case c = MakeCase(name);
  const plant::SimulationResult rk4 = plant::Simulate(c.model, c.inputs, c.duration_s, {});
  plant::SimulationOptions options;
  options.integrator = kind;
  const plant::SimulationResult cv = plant::Simulate(c.model, c.inputs, c.duration_s, options);
  ASSERT_TRUE(cv.ok) << cv.error;
  const Deviation d = Compare(cv, rk4);
  // Class B of docs/model.md 10. RK4 stands in for the reference (it agrees with it to 1e-9).
  if (name == "pit") {
    EXPECT_LT(d.positions, 1e-4);
    EXPECT_LT(d.body_rates, 1e-4);
    EXPECT_LT(d.loads_forces, 1e-4);
    EXPECT_LT(d.wheel_rates, 1e-3);
  } else {
    EXPECT_LT(d.positions, 1e-6);
    EXPECT_LT(d.body_rates, 1e-6);
    EXPECT_LT(d.loads_forces, 1e-6);
    EXPECT_LT(d.wheel_rates, 1e-6);
  }
  // The metrics, on the same 0.5 ms grid, agree too.
  EXPECT_NEAR(cv.metrics.max_roll_deg / rk4.metrics.max_roll_deg, 1.0, 1e-4);
  EXPECT_EQ(cv.metrics.samples, rk4.metrics.samples);
  char figures[160];
  std::snprintf(figures, sizeof figures,
                "positions %.2e body rates %.2e wheel rates %.2e loads %.2e", d.positions,
                d.body_rates, d.wheel_rates, d.loads_forces);
  RecordProperty("deviation_of_scale", figures);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CvodeClassB,
                         ::testing::Combine(::testing::Values("step", "lc", "pit"),
                                            ::testing::Values(plant::IntegratorKind::kCvodeAdams,
                                                              plant::IntegratorKind::kCvodeBdf)),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) +
                                  (std::get<1>(param_info.param) == plant::IntegratorKind::kCvodeBdf
                                       ? "_bdf"
                                       : "_adams");
                         });

TEST(ExchangeInputs, ReproducesTheSamplesAtBothEndsBitForBit) {
  ExchangeInputs ex;
  const InputSample a{0.0123, {0.01, -0.02, 0.003, 0.0}, {0.5, -0.25, 0.1, 0.0}};
  const InputSample b{-0.031, {0.02, 0.01, -0.004, 1e-3}, {-0.5, 0.3, 0.2, -0.01}};
  const double t0 = 123 * 1e-3, t1 = 124 * 1e-3;
  ex.SetInterval(t0, t1, a, b);
  Inputs in;
  ex.Evaluate(t0, &in);
  EXPECT_EQ(in.delta_rad, a.delta_rad);
  EXPECT_EQ(in.u_m, a.u_m);
  EXPECT_EQ(in.ud_m_per_s, a.ud_m_per_s);
  ex.Evaluate(t1, &in);
  EXPECT_EQ(in.delta_rad, b.delta_rad);
  EXPECT_EQ(in.u_m, b.u_m);
  EXPECT_EQ(in.ud_m_per_s, b.ud_m_per_s);
}

TEST(ExchangeInputs, HermiteIsExactForCubicsAndUdIsItsDerivative) {
  // u(t) = c0 + c1 s + c2 s^2 + c3 s^3 with s = t - t0 is reproduced exactly by cubic Hermite.
  const double c0 = 0.01, c1 = -0.3, c2 = 40.0, c3 = -9000.0;
  auto u = [&](double s) { return c0 + s * (c1 + s * (c2 + s * c3)); };
  auto ud = [&](double s) { return c1 + s * (2 * c2 + s * 3 * c3); };
  const double t0 = 2.0, h = 1e-3;
  InputSample a, b;
  a.u_m = {u(0), 0, 0, 0};
  a.ud_m_per_s = {ud(0), 0, 0, 0};
  b.u_m = {u(h), 0, 0, 0};
  b.ud_m_per_s = {ud(h), 0, 0, 0};
  a.delta_rad = 0.1;
  b.delta_rad = 0.3;
  ExchangeInputs ex;
  ex.SetInterval(t0, t0 + h, a, b);
  for (const double frac : {0.125, 0.25, 0.5, 0.75}) {
    Inputs in;
    ex.Evaluate(t0 + frac * h, &in);
    // tau = (t - t0)/h carries the rounding of t (about 2 ulp of t = 2 s over h = 1 ms, 1e-12),
    // which bounds the agreement; the polynomial itself is reproduced exactly.
    const double tau_rounding = 1e-12;
    EXPECT_NEAR(in.u_m[0], u(frac * h), tau_rounding * h * std::abs(ud(frac * h)) + 1e-17);
    EXPECT_NEAR(in.ud_m_per_s[0], ud(frac * h), 1e-9);
    EXPECT_NEAR(in.delta_rad, 0.1 + frac * 0.2, tau_rounding * 0.2);  // linear steering
  }
}

TEST(ExchangeContract, SampledRunsMeetClassC) {
  // docs/model.md 10: samples at 1 kHz, Hermite road and linear steering, against analytic inputs.
  for (const std::string name : {"step", "lc", "pit"}) {
    SCOPED_TRACE(name);
    const Case c = MakeCase(name);
    const plant::SimulationResult analytic = plant::Simulate(c.model, c.inputs, c.duration_s, {});
    const plant::SimulationResult sampled =
        plant::SimulateSampled(c.model, c.inputs, c.duration_s, 1e-3, {});
    ASSERT_TRUE(sampled.ok) << sampled.error;
    const Deviation d = Compare(sampled, analytic);
    EXPECT_LT(d.positions, 1e-4);
    EXPECT_LT(d.body_rates, 1e-4);
    EXPECT_LT(d.wheel_rates, 1e-3);
    EXPECT_LT(d.loads_forces, 1e-3);
    const auto rel = [](double x, double y) {
      return std::abs(x - y) / std::max(std::abs(y), 1e-300);
    };
    EXPECT_LT(rel(sampled.metrics.max_roll_deg, analytic.metrics.max_roll_deg), 5e-4);
    EXPECT_LT(rel(sampled.metrics.max_ay_m_per_s2, analytic.metrics.max_ay_m_per_s2), 5e-4);
    EXPECT_LT(rel(sampled.metrics.min_fz_n, analytic.metrics.min_fz_n), 5e-4);
    if (name == "step") {
      // The ramp corners lie on the exchange grid: the contract is exact up to rounding.
      EXPECT_LT(d.positions, 1e-12);
    } else {
      // Not exact: the sampled contract really is an approximation of the analytic inputs.
      EXPECT_GT(d.positions, 1e-12);
    }
  }
}

// Records the latest time at which it was evaluated.
class SpyInputs final : public InputSource {
 public:
  explicit SpyInputs(const InputSource& inner) : inner_(inner) {}
  void Evaluate(double t, Inputs* out) const override {
    latest = std::max(latest, t);
    inner_.Evaluate(t, out);
  }
  double NextBreakpoint(double t) const override { return inner_.NextBreakpoint(t); }
  mutable double latest = -1.0;

 private:
  const InputSource& inner_;
};

TEST(Integrators, NeverEvaluateTheInputsPastTheTarget) {
  const Case c = MakeCase("pit");
  const SpyInputs spy(c.inputs);
  Rk4Integrator rk4(c.model, spy, 0.5e-3);
  CvodeIntegrator cvode(c.model, spy, CvodeOptions{});
  for (Integrator* integrator :
       {static_cast<Integrator*>(&rk4), static_cast<Integrator*>(&cvode)}) {
    integrator->Reset(StateVector::Zero());
    for (std::int64_t k = 1; k <= 3000; ++k) {  // exchange steps of 1 ms, through the pit
      spy.latest = -1.0;
      ASSERT_EQ(integrator->AdvanceTo(2 * k, nullptr), StepStatus::kOk) << integrator->error();
      ASSERT_LE(spy.latest, GridTime(2 * k, 0.5e-3)) << "step " << k;
    }
  }
  // CVODE took internal steps of its own, several per exchange step near the pit edges.
  EXPECT_GT(cvode.num_steps(), 100);
  EXPECT_GE(cvode.num_rhs_evals(), cvode.num_steps());
}

class NanInputs final : public InputSource {
 public:
  void Evaluate(double t, Inputs* out) const override {
    *out = Inputs{};
    if (t > 0.1) out->delta_rad = std::numeric_limits<double>::quiet_NaN();
  }
};

TEST(Integrators, ReportANonFiniteState) {
  const Model m = testing::MakeModel(testing::PaperParams(), 20.0);
  const NanInputs nan;
  Rk4Integrator rk4(m, nan, 0.5e-3);
  rk4.Reset(StateVector::Zero());
  EXPECT_EQ(rk4.AdvanceTo(1000, nullptr), StepStatus::kIntegratorFailed);
  EXPECT_NE(rk4.error().find("not finite"), std::string::npos) << rk4.error();
  CvodeIntegrator cvode(m, nan, CvodeOptions{});
  cvode.Reset(StateVector::Zero());
  EXPECT_EQ(cvode.AdvanceTo(1000, nullptr), StepStatus::kIntegratorFailed);
  EXPECT_NE(cvode.error().find("CVODE"), std::string::npos) << cvode.error();
}

TEST(Integrators, ThatCannotBeSetUpAreNeverMade) {
  // Construction throws, with the reason; no integrator or run exists in a failed state.
  const Model m = testing::MakeModel(testing::PaperParams(), 20.0);
  const scenario::ProfileInputs none{scenario::NoSteer{}, scenario::SmoothRoad{}};
  CvodeOptions bad;
  bad.rtol = -1.0;  // CVodeSStolerances refuses it
  try {
    CvodeIntegrator cvode(m, none, bad);
    ADD_FAILURE() << "a CVODE integrator with rtol < 0 was made";
  } catch (const IntegratorError& e) {
    EXPECT_NE(std::string(e.what()).find("CVodeSStolerances"), std::string::npos) << e.what();
  }
  SimulationOptions options;
  options.integrator = IntegratorKind::kCvodeAdams;
  options.cvode = bad;
  EXPECT_THROW(Simulate(m, none, 1.0, options), IntegratorError);
  EXPECT_THROW(SimulateSampled(m, none, 1.0, 1e-3, options), IntegratorError);
  // Grids that do not fit: refused before any step, with the same reasons as before.
  options = SimulationOptions{};
  try {
    Simulate(m, none, 1.00025, options);
    ADD_FAILURE() << "a duration of 2000.5 steps was run";
  } catch (const IntegratorError& e) {
    EXPECT_STREQ(e.what(), "duration is not a whole number of steps");
  }
  options.output_interval_s = 0.3e-3;
  try {
    Simulate(m, none, 1.0, options);
    ADD_FAILURE() << "an output interval of 0.6 steps was run";
  } catch (const IntegratorError& e) {
    EXPECT_STREQ(e.what(), "output interval is not a whole number of steps");
  }
}

}  // namespace
}  // namespace roadrig::plant
