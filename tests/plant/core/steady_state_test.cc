// docs/model.md 11.3 (c): steady-state yaw-rate gain against the linear bicycle model, with the
// Richardson case; 11.4 (d): roll angle and load transfer per lateral acceleration.

#include <gtest/gtest.h>

#include <cmath>

#include "plant/core/tyre.h"
#include "plant/integrator/simulate.h"
#include "scenario/profile_inputs.h"
#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

using testing::kRadPerDeg;

// Camber thrust and trail off: the tyre is exactly a Calspan curve (docs/model.md 11.3).
VehicleParams PureCalspan() {
  VehicleParams p = testing::PaperParams();
  p.tyre.cgam_per_rad = 0.0;
  p.tyre.tp0_m = 0.0;
  return p;
}

struct SteadyState {
  double gain;  // r(T_end)/delta0 [1/s]
  plant::TraceRow end;
};

SteadyState RunStep(const VehicleParams& p, double speed, double delta0_deg, double t_end) {
  const Model m = testing::MakeModel(p, speed);
  const scenario::ProfileInputs inputs{driver::StepSteer{delta0_deg * kRadPerDeg, 0.1, 0.15},
                                       scenario::SmoothRoad{}};
  plant::SimulationOptions options;
  options.output_interval_s = 0.5e-3 * 200;
  const plant::SimulationResult r = plant::Simulate(m, inputs, t_end, options);
  EXPECT_TRUE(r.ok) << r.error;
  return {r.final_state[kR] / (delta0_deg * kRadPerDeg), r.trace.back()};
}

double BicycleGain(const Model& m, double speed) {
  const DerivedQuantities& d = m.derived();
  const VehicleParams& p = m.params();
  const double cf = 2.0 * CorneringStiffness(p.tyre, d.fz0_front_n);
  const double cr = 2.0 * CorneringStiffness(p.tyre, d.fz0_rear_n);
  const double k_us = 2.0 * d.fz0_front_n / cf - 2.0 * d.fz0_rear_n / cr;  // rad per g
  EXPECT_NEAR(k_us, 0.00590465, 5e-9);
  return speed / (d.wheelbase_m + k_us * speed * speed / p.g_m_per_s2);
}

TEST(BicycleModel, SteadyYawGainMatchesModel11_3) {
  const VehicleParams p = PureCalspan();
  struct Case {
    double speed, delta_deg, t_end;
    const char* bicycle;
    const char* model;
    double tolerance;  // on |model/bicycle - 1|, from docs/model.md 11.3
  };
  const Case cases[] = {{10, 0.2, 12, "3.496271", "3.495891", 5e-4},
                        {20, 0.05, 10, "6.577302", "6.574811", 1e-3},
                        {20, 0.1, 10, "6.577302", "6.572114", 2e-3},
                        {30, 0.05, 10, "8.977436", "8.962665", 3e-3}};
  for (const Case& c : cases) {
    SCOPED_TRACE("V " + std::to_string(c.speed) + " delta " + std::to_string(c.delta_deg));
    const double bicycle = BicycleGain(testing::MakeModel(p, c.speed), c.speed);
    const testing::Printed want_bicycle = testing::ParsePrinted(c.bicycle);
    EXPECT_NEAR(bicycle, want_bicycle.value, want_bicycle.rounding);
    const double gain = RunStep(p, c.speed, c.delta_deg, c.t_end).gain;
    EXPECT_LT(std::abs(gain / bicycle - 1.0), c.tolerance);
    // Regression against the reference run, to its printed digits.
    const testing::Printed want_model = testing::ParsePrinted(c.model);
    EXPECT_NEAR(gain, want_model.value, want_model.rounding + 1e-9 * want_model.value);
  }
}

TEST(BicycleModel, RichardsonExtrapolationRemovesTheFirstOrderTerm) {
  const VehicleParams p = PureCalspan();
  const double g1 = RunStep(p, 20.0, 0.05, 10.0).gain;
  const double g2 = RunStep(p, 20.0, 0.1, 10.0).gain;
  const double extrapolated = 2.0 * g1 - g2;
  const double bicycle = BicycleGain(testing::MakeModel(p, 20.0), 20.0);
  EXPECT_LT(std::abs(extrapolated / bicycle - 1.0), 1e-4);  // docs/model.md 11.3
  EXPECT_NEAR(extrapolated, 6.577508, 5e-7 + 1e-9 * 6.6);
  // The model approaches the bicycle value linearly: halving delta about halves the deficit
  // (2.08 here; the rest is the second-order term that Richardson leaves, 3.1e-5).
  EXPECT_NEAR((bicycle - g2) / (bicycle - g1), 2.0, 0.15);
}

// Closed form of docs/model.md 11.4, computed from the parameters.
struct RollClosedForm {
  double phi_per_ay;  // rad per m/s^2
  double gam_per_ay;
  double front_transfer;  // N per m/s^2
  double rear_transfer;
};

RollClosedForm ClosedForm(const Model& m) {
  const VehicleParams& p = m.params();
  const DerivedQuantities& d = m.derived();
  auto series = [](double a, double b) { return a * b / (a + b); };
  const double kf_s = d.k_wf_n_per_m * p.tf_m * p.tf_m / 2.0 +
                      p.ktf_n_m_per_rad * std::pow(d.rho_b * p.tf_m / p.lpp_m, 2);
  const double kr_s = 2.0 * p.kr_n_per_m * p.tk_m * p.tk_m;
  const double kf_t = p.kt_n_per_m * p.tf_m * p.tf_m / 2.0;
  const double kr_t = p.kt_n_per_m * p.tr_m * p.tr_m / 2.0;
  const double fyf = (p.lr_m * d.mt_kg + d.e_u_kg_m) / d.wheelbase_m;
  const double fyr = (p.lf_m * d.mt_kg - d.e_u_kg_m) / d.wheelbase_m;
  const double ms_hs = p.ms_kg * d.h_s_m;
  RollClosedForm c;
  c.phi_per_ay =
      (ms_hs + kf_s * p.hf_m * fyf / (kf_t + kf_s) + kr_s * p.hr_m * fyr / (kr_t + kr_s)) /
      (series(kf_s, kf_t) + series(kr_s, kr_t) - ms_hs * p.g_m_per_s2);
  c.gam_per_ay = (kr_s * c.phi_per_ay + p.hr_m * fyr) / (kr_t + kr_s);
  c.front_transfer =
      p.kt_n_per_m * (p.tf_m / 2.0) * (kf_s * c.phi_per_ay + p.hf_m * fyf) / (kf_t + kf_s);
  c.rear_transfer = p.kt_n_per_m * (p.tr_m / 2.0) * c.gam_per_ay;
  return c;
}

TEST(RollPerG, ClosedFormValuesOfModel11_4) {
  const RollClosedForm c = ClosedForm(testing::MakeModel(PureCalspan(), 20.0));
  EXPECT_NEAR(c.phi_per_ay, 5.019448e-3, 5e-10);
  EXPECT_NEAR(c.phi_per_ay * 9.81 * testing::kDegPerRad, 2.821289, 5e-7);
  EXPECT_NEAR(c.gam_per_ay, 1.031311e-3, 5e-10);
  EXPECT_NEAR(c.front_transfer, 178.387, 5e-4);
  EXPECT_NEAR(c.rear_transfer, 135.837, 5e-4);
}

TEST(RollPerG, SimulatedSteadyStateMatchesTheClosedForm) {
  const VehicleParams p = PureCalspan();
  struct Case {
    double speed, delta_deg, t_end;
  };
  for (const Case c : {Case{10, 0.2, 12}, Case{20, 0.05, 10}, Case{30, 0.05, 10}}) {
    SCOPED_TRACE("V " + std::to_string(c.speed));
    const Model m = testing::MakeModel(p, c.speed);
    const RollClosedForm want = ClosedForm(m);
    const plant::TraceRow end = RunStep(p, c.speed, c.delta_deg, c.t_end).end;
    const double ay = end.outputs.ay;
    // 1e-4 relative on phi/a_y, 1e-3 on the load transfers (docs/model.md 11.4).
    EXPECT_NEAR(end.x[kPhi] / ay / want.phi_per_ay, 1.0, 1e-4);
    EXPECT_NEAR((end.outputs.fz_n[0] - end.outputs.fz_n[1]) / (2 * ay) / want.front_transfer, 1.0,
                1e-3);
    EXPECT_NEAR((end.outputs.fz_n[2] - end.outputs.fz_n[3]) / (2 * ay) / want.rear_transfer, 1.0,
                1e-3);
    EXPECT_NEAR(end.x[kGam] / ay / want.gam_per_ay, 1.0, 1e-3);
  }
}

}  // namespace
}  // namespace roadrig::plant
