// docs/model.md 3.2, 6.2, 6.3 and Appendix A: derived quantities, the mass matrix, K and C, the
// static tyre reference; 11.1: static equilibrium and rigid-body invariance.

#include "plant/core/model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plant/core/tyre.h"
#include "plant/integrator/rk4.h"
#include "scenario/profile_inputs.h"
#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

using testing::ParsePrinted;

void ExpectPrinted(double got, const char* text, double rel = 1e-12) {
  const testing::Printed want = ParsePrinted(text);
  EXPECT_NEAR(got, want.value, want.rounding + rel * std::abs(want.value)) << "want " << text;
}

TEST(DerivedQuantities, MatchModel3_2) {
  const Model m = testing::MakeModel(testing::PaperParams(), 30.0);
  const DerivedQuantities& d = m.derived();
  ExpectPrinted(d.wheelbase_m, "2.8");
  ExpectPrinted(d.h_rc_m, "0.27");
  ExpectPrinted(d.h_s_m, "0.23");
  ExpectPrinted(d.motion_ratio, "0.833333");
  ExpectPrinted(d.k_wf_n_per_m, "13888.889");
  ExpectPrinted(d.c_wf_n_s_per_m, "1388.889");
  ExpectPrinted(d.rho_b, "0.398333");
  ExpectPrinted(d.k_b_n_per_m, "7933.472");
  ExpectPrinted(d.kappa_f, "0.3547963");
  ExpectPrinted(d.mt_kg, "1001");
  ExpectPrinted(d.e_u_kg_m, "-2.5");
  ExpectPrinted(d.izp_kg_m2, "341.27968");
  ExpectPrinted(d.ixs_kg_m2, "544.965");
  ExpectPrinted(d.fz0_front_n, "2625.926786");
  ExpectPrinted(d.fz0_rear_n, "2283.978214");
  // Tyre stiffness at the static loads and the understeer gradient (docs/model.md 3.2).
  const TyreParams& t = m.params().tyre;
  ExpectPrinted(CorneringStiffness(t, d.fz0_front_n), "28080.849");
  ExpectPrinted(CorneringStiffness(t, d.fz0_rear_n), "26070.301");
  ExpectPrinted(d.understeer_rad_per_g, "0.00590465");
}

TEST(MassMatrix, MatchesModel6_2AndAppendixA) {
  const Model m = testing::MakeModel(testing::PaperParams(), 30.0);
  const MassMatrix& mm = m.mass_matrix();
  // The baseline entries are exact decimals (docs/model.md 6.2): compare to 1e-9.
  MassMatrix want = MassMatrix::Zero();
  want(0, 0) = 1001.0;
  want(0, 2) = want(2, 0) = -195.5;
  want(0, 4) = want(4, 0) = -2.5;
  want(1, 1) = 850.0;
  want(2, 2) = 544.965;
  want(2, 4) = want(4, 2) = -150.0;
  want(3, 3) = 2460.0;
  want(3, 4) = want(4, 3) = -100.0;
  want(4, 4) = 3541.27968;
  want(5, 5) = want(6, 6) = 40.0;
  want(7, 7) = 71.0;
  want(8, 8) = 70.0;
  EXPECT_LT((mm - want).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(mm, mm.transpose());
}

TEST(StaticTyreReference, MatchesModel6_3v) {
  const Model m = testing::MakeModel(testing::PaperParams(), 30.0);
  const GeneralizedVector& q0 = m.q_tyre0();
  const char* want[9] = {"0",          "32.52139",   "0",          "-42.27781", "0",
                         "2609.66609", "2609.66609", "4567.95643", "0"};
  for (int k = 0; k < 9; ++k) ExpectPrinted(q0[k], want[k]);
}

// Appendix A, K and C: the suspension forces are linear in the ride coordinates and rates, so
// the columns of -dQ/dq are the forces of unit displacements (exact up to rounding).
TEST(SuspensionMatrices, MatchAppendixA) {
  VehicleParams p = testing::PaperParams();
  // Isolate Q_susp + Q_grav: no tyre vertical spring or damper, no camber thrust.
  p.kt_n_per_m = 0.0;
  p.ct_n_s_per_m = 0.0;
  p.tyre.cgam_per_rad = 0.0;
  const Model m = testing::MakeModel(p, 0.0);
  const int ride[7] = {kZ, kPhi, kTheta, kZ1, kZ2, kZ3, kGam};
  const int rows[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  const char* k_want[9][7] = {
      {"0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000"},
      {"67777.7778", "0.0000", "23888.8889", "-13888.8889", "-13888.8889", "-40000.0000", "0.0000"},
      {"0.0000", "52146.6009", "0.0000", "22644.1892", "-22644.1892", "0.0000", "-19600.0000"},
      {"23888.8889", "0.0000", "136944.4444", "18055.5556", "18055.5556", "-60000.0000", "0.0000"},
      {"0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000"},
      {"-13888.8889", "22644.1892", "18055.5556", "21822.3611", "-7933.4722", "0.0000", "0.0000"},
      {"-13888.8889", "-22644.1892", "18055.5556", "-7933.4722", "21822.3611", "0.0000", "0.0000"},
      {"-40000.0000", "0.0000", "-60000.0000", "0.0000", "0.0000", "40000.0000", "0.0000"},
      {"0.0000", "-19600.0000", "0.0000", "0.0000", "0.0000", "0.0000", "19600.0000"}};
  const char* c_want[9][7] = {
      {"0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000"},
      {"5774.1239", "0.0000", "883.4080", "-1388.8889", "-1388.8889", "-2996.3461", "0.0000"},
      {"0.0000", "2687.3540", "0.0000", "1056.9444", "-1056.9444", "0.0000", "-1078.6846"},
      {"883.4080", "0.0000", "11436.2231", "1805.5556", "1805.5556", "-4494.5191", "0.0000"},
      {"0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000", "0.0000"},
      {"-1388.8889", "1056.9444", "1805.5556", "1388.8889", "0.0000", "0.0000", "0.0000"},
      {"-1388.8889", "-1056.9444", "1805.5556", "0.0000", "1388.8889", "0.0000", "0.0000"},
      {"-2996.3461", "0.0000", "-4494.5191", "0.0000", "0.0000", "2996.3461", "0.0000"},
      {"0.0000", "-1078.6846", "0.0000", "0.0000", "0.0000", "0.0000", "1078.6846"}};
  const Inputs in;
  for (int col = 0; col < 7; ++col) {
    StateVector x = StateVector::Zero();
    x[ride[col]] = 1.0;
    GeneralizedVector f;
    CalcGeneralizedForces(m, x, in, &f);
    StateVector xd = StateVector::Zero();
    xd[ride[col] + kSpeedOffset] = 1.0;
    GeneralizedVector fd;
    CalcGeneralizedForces(m, xd, in, &fd);
    for (const int row : rows) {
      SCOPED_TRACE("row " + std::to_string(row) + " col " + std::to_string(col));
      ExpectPrinted(-f[row], k_want[row][col], 1e-9);
      ExpectPrinted(-fd[row], c_want[row][col], 1e-9);
    }
  }
}

// docs/model.md 11.1 (a): x(0) = 0 on a flat road at delta = 0 stays exactly 0.
TEST(StaticEquilibrium, StaysAtRestFor10s) {
  const VehicleParams p = testing::PaperParams();
  for (const double speed : {10.0, 30.0}) {
    const Model m = testing::MakeModel(p, speed);
    const scenario::ProfileInputs none{scenario::NoSteer{}, scenario::SmoothRoad{}};
    Rk4Integrator rk4(m, none, 0.5e-3);
    rk4.Reset(StateVector::Zero());
    ASSERT_EQ(rk4.AdvanceTo(20000, nullptr), StepStatus::kOk);
    const StateVector& x = rk4.state();
    EXPECT_LT(x.head<kNumDynamicStates>().cwiseAbs().maxCoeff(), 1e-12) << "V = " << speed;
    EXPECT_NEAR(x[kX], speed * 10.0, 1e-9 * speed * 10.0);  // X is the distance run
  }
}

TEST(StaticEquilibrium, LoadsAndCamberThrustsAtRest) {
  const Model m = testing::MakeModel(testing::PaperParams(), 30.0);
  Outputs y;
  CalcOutputs(m, StateVector::Zero(), Inputs{}, &y);
  ExpectPrinted(y.fz_n[0], "2625.926786");
  ExpectPrinted(y.fz_n[1], "2625.926786");
  ExpectPrinted(y.fz_n[2], "2283.978214");
  ExpectPrinted(y.fz_n[3], "2283.978214");
  ExpectPrinted(y.fy_n[0], "45.831");
  ExpectPrinted(y.fy_n[1], "-45.831");
  EXPECT_EQ(y.fy_n[0], -y.fy_n[1]);
  EXPECT_EQ(y.ay, 0.0);
  EXPECT_EQ(y.az, 0.0);
}

// Rigid-body invariance (docs/model.md 11.1): a rigid motion of the whole vehicle loads no spring
// and no damper; only the roll gravity term remains.
TEST(RigidBodyInvariance, HeaveRollAndPitchLoadNoSuspension) {
  VehicleParams p = testing::PaperParams();
  p.kt_n_per_m = 0.0;  // isolate the suspension (tyre forces are external, 6.3 iv)
  p.ct_n_s_per_m = 0.0;
  p.tyre.cgam_per_rad = 0.0;
  const Model m = testing::MakeModel(p, 0.0);
  const double c = 0.01, e = 0.02;
  const double half_tf = p.tf_m / 2.0;
  StateVector heave = StateVector::Zero();
  heave[kZ] = heave[kZ1] = heave[kZ2] = heave[kZ3] = c;
  StateVector roll = StateVector::Zero();
  roll[kPhi] = roll[kGam] = e;
  roll[kZ1] = -half_tf * e;
  roll[kZ2] = half_tf * e;
  StateVector pitch = StateVector::Zero();
  pitch[kTheta] = e;
  pitch[kZ1] = pitch[kZ2] = -p.lf_m * e;
  pitch[kZ3] = p.lr_m * e;
  const double roll_gravity = p.ms_kg * p.g_m_per_s2 * m.derived().h_s_m;
  for (const auto& [name, q] :
       {std::pair{"heave", heave}, std::pair{"roll", roll}, std::pair{"pitch", pitch}}) {
    SCOPED_TRACE(name);
    // The same motion as displacements and as rates.
    StateVector rates = StateVector::Zero();
    rates.segment<kNumCoordinates>(kSpeedOffset) = q.head<kNumCoordinates>();
    for (const StateVector& x : {q, rates}) {
      GeneralizedVector f;
      CalcGeneralizedForces(m, x, Inputs{}, &f);
      GeneralizedVector want = GeneralizedVector::Zero();
      want[2] = roll_gravity * x[kPhi];
      // Scale: what one spring would push for this displacement; rounding only.
      EXPECT_LT((f - want).cwiseAbs().maxCoeff(), 1e-12 * 1e5) << f.transpose();
    }
    // The ARB is not twisted either.
    Outputs y;
    CalcOutputs(m, q, Inputs{}, &y);
    EXPECT_NEAR(y.theta_b_rad, 0.0, 1e-15);
  }
}

TEST(ModelCreate, RejectsAMassMatrixThatIsNotPositiveDefinite) {
  VehicleParams p = testing::PaperParams();
  p.ixz_kg_m2 = 5000.0;  // |Ixz| > sqrt(Ixs (Iz + Izp)): not a rigid body
  ModelError error;
  EXPECT_FALSE(Model::Create(p, 30.0, &error).has_value());
  EXPECT_EQ(error.key, "mass_matrix");
}

TEST(ModelCreate, RejectsNonFiniteValuesAndZeroDivisors) {
  ModelError error;
  VehicleParams p = testing::PaperParams();
  p.kf_n_per_m = std::nan("");
  EXPECT_FALSE(Model::Create(p, 30.0, &error).has_value());
  p = testing::PaperParams();
  p.m1_kg = 0.0;
  EXPECT_FALSE(Model::Create(p, 30.0, &error).has_value());
  EXPECT_EQ(error.key, "m1_kg");
  p = testing::PaperParams();
  EXPECT_FALSE(Model::Create(p, -1.0, &error).has_value());
  EXPECT_EQ(error.key, "speed_mps");
}

}  // namespace
}  // namespace roadrig::plant
