// docs/model.md 11.5 (e): energy conservation of the undamped, frictionless model at rest;
// 11.6 (f): mirror symmetry of left and right manoeuvres.

#include <gtest/gtest.h>

#include <cmath>

#include "plant/integrator/rk4.h"
#include "plant/integrator/simulate.h"
#include "scenario/cases.h"
#include "scenario/profile_inputs.h"
#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

using testing::kRadPerDeg;

// Total energy of docs/model.md 11.5: kinetic 1/2 w^T M w plus the potential of 6.1 with the tyre
// springs written as 1/2 kt xi^2. Computed from the energies, not from K, so that the test also
// checks that the forces of the RHS derive from this potential.
double Energy(const Model& m, const StateVector& x) {
  const VehicleParams& p = m.params();
  const DerivedQuantities& d = m.derived();
  Outputs y;
  CalcOutputs(m, x, Inputs{}, &y);
  const GeneralizedVector w = x.segment<kNumCoordinates>(kSpeedOffset);
  double e = 0.5 * w.dot(m.mass_matrix() * w);
  e += 0.5 * d.k_wf_n_per_m * (y.s1_m * y.s1_m + y.s2_m * y.s2_m);
  e += 0.5 * p.ktf_n_m_per_rad * y.theta_b_rad * y.theta_b_rad;
  e += 0.5 * p.kr_n_per_m * (y.delta3_m * y.delta3_m + y.delta4_m * y.delta4_m);
  e -= 0.5 * p.ms_kg * p.g_m_per_s2 * d.h_s_m * x[kPhi] * x[kPhi];
  for (const double xi : y.xi_m) e += 0.5 * p.kt_n_per_m * xi * xi;
  return e;
}

class MinLoadObserver final : public StepObserver {
 public:
  void OnSample(const StepSample& s) override {
    for (const double fz : s.outputs.fz_n) min_fz = std::min(min_fz, fz);
  }
  double min_fz = 1e300;
};

TEST(EnergyConservation, Model11_5) {
  VehicleParams p = testing::PaperParams();
  p.cf_n_s_per_m = p.cr_n_s_per_m = p.ct_n_s_per_m = 0.0;
  p.tyre.mu0 = 0.0;  // no lateral force or moment: the guard of docs/model.md 7.4
  p.tyre.cgam_per_rad = 0.0;
  const Model m = testing::MakeModel(p, 0.0);
  StateVector x0 = StateVector::Zero();
  x0[kZ] = 0.01;
  x0[kPhi] = 0.01;
  x0[kTheta] = -0.005;
  x0[kZ1] = 0.002;
  x0[kZ2] = -0.001;
  x0[kZ3] = 0.003;
  x0[kGam] = 0.002;
  x0[kV] = 0.1;
  x0[kZd] = 0.05;
  x0[kPhid] = -0.02;
  x0[kR] = 0.05;
  const double e0 = Energy(m, x0);
  EXPECT_NEAR(e0, 20.10661, 5e-6);
  const scenario::ProfileInputs none{scenario::NoSteer{}, scenario::SmoothRoad{}};
  Rk4Integrator rk4(m, none, 0.25e-3);
  rk4.Reset(x0);
  MinLoadObserver loads;
  double worst = 0.0;
  for (int n = 1; n <= 40000; ++n) {  // 10 s at h = 0.25 ms
    ASSERT_EQ(rk4.AdvanceTo(n, &loads), StepStatus::kOk);
    worst = std::max(worst, std::abs(Energy(m, rk4.state()) / e0 - 1.0));
  }
  // The reference gives 3.0e-9; 1e-7 is docs/model.md's tolerance.
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(worst, 0.0);  // RK4 is not symplectic: exact conservation would be suspicious
  EXPECT_GT(loads.min_fz, 0.0) << "no tyre may lift off";
}

// The mirror image of a state: lateral quantities change sign, left and right wheels swap.
StateVector Mirror(const StateVector& x) {
  StateVector m = x;
  for (const int i : {kY, kPhi, kPsi, kGam, kV, kPhid, kR, kGamd}) m[i] = -x[i];
  m[kZ1] = x[kZ2];
  m[kZ2] = x[kZ1];
  m[kZ1d] = x[kZ2d];
  m[kZ2d] = x[kZ1d];
  return m;
}

plant::SimulationResult StepRun(const VehicleParams& p, double delta_deg) {
  const Model m = testing::MakeModel(p, 30.0);
  const scenario::ProfileInputs in{driver::StepSteer{delta_deg * kRadPerDeg, 0.5, 0.15},
                                   scenario::SmoothRoad{}};
  return plant::Simulate(m, in, 4.0, plant::SimulationOptions{});
}

void ExpectMirrored(const plant::SimulationResult& a, const plant::SimulationResult& b) {
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    worst = std::max(worst, (Mirror(a.trace[i].x) - b.trace[i].x).cwiseAbs().maxCoeff());
  }
  // 1e-12 absolute (docs/model.md 11.6; the reference reaches 4.4e-16).
  EXPECT_LT(worst, 1e-12);
}

TEST(MirrorSymmetry, LeftAndRightStepSteersWithIyzZero) {
  VehicleParams p = testing::PaperParams();
  p.iyz_kg_m2 = 0.0;
  p.ixy_kg_m2 = 0.0;
  ExpectMirrored(StepRun(p, 2.0), StepRun(p, -2.0));
}

TEST(MirrorSymmetry, RightAndLeftPits) {
  VehicleParams p = testing::PaperParams();
  p.iyz_kg_m2 = 0.0;
  const auto pit = scenario::PaperCase("pit", p.lf_m + p.lr_m);
  const Model m = testing::MakeModel(p, pit->speed_mps);
  road::PitRoad right = std::get<road::PitRoad>(pit->road);
  road::PitRoad left = right;
  left.side = road::PitSide::kLeft;
  const auto a = plant::Simulate(m, scenario::ProfileInputs{scenario::NoSteer{}, right}, 5.0, {});
  const auto b = plant::Simulate(m, scenario::ProfileInputs{scenario::NoSteer{}, left}, 5.0, {});
  ExpectMirrored(a, b);
}

TEST(MirrorSymmetry, BaselineIyzBreaksThePitchSymmetry) {
  const VehicleParams p = testing::PaperParams();
  // theta(4 s) = -0.26385 deg for +2 deg and -0.26443 deg for -2 deg (docs/model.md 11.6).
  const double plus = StepRun(p, 2.0).final_state[kTheta] * testing::kDegPerRad;
  const double minus = StepRun(p, -2.0).final_state[kTheta] * testing::kDegPerRad;
  EXPECT_NEAR(plus, -0.26385, 5e-6);
  EXPECT_NEAR(minus, -0.26443, 5e-6);
}

}  // namespace
}  // namespace roadrig::plant
