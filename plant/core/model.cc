#include "plant/core/model.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "plant/core/tyre.h"

namespace roadrig::plant {

// Lateral sign sigma_i of docs/model.md 2.2 is written out in the expressions below: wheels 1 and 3
// (index 0 and 2) are on the right (-1), wheels 2 and 4 on the left (+1). Sums are grouped as
// (right + left) pairs so that a mirrored manoeuvre gives mirrored bits (docs/model.md 11.6).

struct ModelAccess {
  static const double (&BlockInverse(const Model& m))[4][4] { return m.block_inverse_; }
  static const Model::Coefficients& Coef(const Model& m) { return m.coef_; }
};

namespace {

/// Tyre contribution to the generalized forces (docs/model.md 6.3 iv), from loads, lateral forces
/// and moments. Shared by the RHS and by the static reference Q_tyre^0; inline, so that the RHS
/// pays no call for it (as a call it would cost 6 % of a step).
inline void AddTyreForces(const VehicleParams& p, const DerivedQuantities& d, const WheelArray& fz,
                          const WheelArray& fy, const WheelArray& mz, double cos_delta,
                          double sin_delta, GeneralizedVector* q) {
  const double half_tf = 0.5 * p.tf_m;
  const double half_tr = 0.5 * p.tr_m;
  const double fyh1 = fy[0] * cos_delta;
  const double fyh2 = fy[1] * cos_delta;
  const double fyh3 = fy[2];
  const double fyh4 = fy[3];
  // Front jacking J_i = sigma_i kappa_f F_yH,i.
  const double j1 = -(d.kappa_f * fyh1);
  const double j2 = d.kappa_f * fyh2;
  const double jsum = j1 + j2;
  auto& f = *q;
  f[0] += (fyh1 + fyh2) + (fyh3 + fyh4);
  f[1] += -jsum;
  f[3] += p.lf_m * jsum;
  f[4] += p.lf_m * (fy[0] + fy[1]) * cos_delta + half_tf * (fy[1] - fy[0]) * sin_delta -
          p.lr_m * (fy[2] + fy[3]) + ((mz[0] + mz[1]) + (mz[2] + mz[3]));
  f[5] += j1 + fz[0];
  f[6] += j2 + fz[1];
  f[7] += fz[2] + fz[3];
  f[8] += p.hr_m * (fyh3 + fyh4) + half_tr * (fz[3] - fz[2]);
}

/// Tangent of the slip angle alpha = delta_i - atan2(vy, vx) (docs/model.md 7.2), computed
/// algebraically: tan(delta - atan(q)) = (tan(delta) - q)/(1 + tan(delta) q) with q = vy/vx,
/// written with one division as (tan(delta) vx - vy)/(vx + tan(delta) vy). The identity holds for
/// any vx (tan has period pi, and scaling both terms by vx changes nothing), and it avoids
/// tan(atan2()) in the RHS (docs/performance.md). Only vx = vy = 0 (a wheel at rest) is left to
/// the library, where atan2(0, 0) = 0.
inline double TanSlip(double tan_delta, double vy, double vx, double delta) {
  const double den = vx + tan_delta * vy;
  if (den == 0.0) return std::tan(delta - std::atan2(vy, vx));
  return (tan_delta * vx - vy) / den;
}

/// sin, cos and tan of delta, from `trig` when it holds the same bits of delta (and into it when
/// not), else from one sincos call and one division.
inline void SteerAngleTrig(double delta, SteerTrig* trig, double* sin_delta, double* cos_delta,
                           double* tan_delta) {
  std::uint64_t key = 0;
  std::memcpy(&key, &delta, sizeof key);
  if (trig != nullptr && trig->valid && trig->key == key) {
    *sin_delta = trig->sin;
    *cos_delta = trig->cos;
    *tan_delta = trig->tan;
    return;
  }
  double s = 0.0, c = 1.0;
  ::sincos(delta, &s, &c);  // one libm call for both (glibc; same values)
  const double t = s / c;
  *sin_delta = s;
  *cos_delta = c;
  *tan_delta = t;
  if (trig != nullptr) *trig = SteerTrig{true, key, s, c, t};
}

// How much of Outputs an evaluation fills.
enum class Detail { kNone, kCore, kFull };

template <Detail kDetail>
void Evaluate(const Model& model, const StateVector& x, const Inputs& in, GeneralizedVector* fout,
              StateVector* xdot, Outputs* out, SteerTrig* trig) {
  const VehicleParams& p = model.params();
  const DerivedQuantities& d = model.derived();
  const auto& c = ModelAccess::Coef(model);
  const double speed = model.speed_mps();
  const double half_tf = 0.5 * p.tf_m;
  const double half_tr = 0.5 * p.tr_m;

  const double z = x[kZ], phi = x[kPhi], theta = x[kTheta], psi = x[kPsi];
  const double z1 = x[kZ1], z2 = x[kZ2], z3 = x[kZ3], gam = x[kGam];
  const double v = x[kV], zd = x[kZd], phid = x[kPhid], thetad = x[kThetad], r = x[kR];
  const double z1d = x[kZ1d], z2d = x[kZ2d], z3d = x[kZ3d], gamd = x[kGamd];

  // 5.2 front travel (bump positive) and 5.3 anti-roll bar.
  const double s1 = z1 - z + p.lf_m * theta + half_tf * phi;
  const double s2 = z2 - z + p.lf_m * theta - half_tf * phi;
  const double sd1 = z1d - zd + p.lf_m * thetad + half_tf * phid;
  const double sd2 = z2d - zd + p.lf_m * thetad - half_tf * phid;
  const double warp = s2 - s1;
  const double theta_b = c.arb_ratio * warp;
  const double p_bar = c.arb_gain * theta_b;
  const double p1 = d.k_wf_n_per_m * s1 + d.c_wf_n_s_per_m * sd1 - p_bar;
  const double p2 = d.k_wf_n_per_m * s2 + d.c_wf_n_s_per_m * sd2 + p_bar;

  // 5.4 rear axle springs and inclined dampers.
  const double body_heave_r = z + p.lr_m * theta;
  const double body_rate_r = zd + p.lr_m * thetad;
  const double delta3 = (z3 - p.tk_m * gam) - (body_heave_r - p.tk_m * phi);
  const double delta4 = (z3 + p.tk_m * gam) - (body_heave_r + p.tk_m * phi);
  const double dd3 = (z3d - p.td_m * gamd) - (body_rate_r - p.td_m * phid);
  const double dd4 = (z3d + p.td_m * gamd) - (body_rate_r + p.td_m * phid);
  const double fk3 = p.kr_n_per_m * delta3, fk4 = p.kr_n_per_m * delta4;
  const double fc3 = d.cr_eff_n_s_per_m * dd3, fc4 = d.cr_eff_n_s_per_m * dd4;
  const double rear_sum = (fk3 + fc3) + (fk4 + fc4);
  const double rear_moment = (p.tk_m * fk4 + p.td_m * fc4) - (p.tk_m * fk3 + p.td_m * fc3);

  // 6.3 (i) suspension, (ii) gravity in roll, (iii) speed-dependent inertial terms.
  GeneralizedVector f;
  f[0] = -c.mt_v * r;
  f[1] = (p1 + p2) + rear_sum;
  f[2] = half_tf * (p2 - p1) + rear_moment + c.roll_gravity * phi + c.ms_hs_v * r;
  f[3] = -p.lf_m * (p1 + p2) + p.lr_m * rear_sum;
  f[4] = -c.e_u_v * r;
  f[5] = -p1;
  f[6] = -p2;
  f[7] = -rear_sum;
  f[8] = -rear_moment;

  // 5.5 and 7.1 normal loads with lift-off.
  const WheelArray w = {z1, z2, z3 - half_tr * gam, z3 + half_tr * gam};
  const WheelArray wd = {z1d, z2d, z3d - half_tr * gamd, z3d + half_tr * gamd};
  WheelArray xi, fz;
  for (int i = 0; i < kNumWheels; ++i) {
    xi[i] = in.u_m[i] - w[i];
    const double xid = in.ud_m_per_s[i] - wd[i];
    fz[i] = std::max(0.0, model.static_load_n(i) + p.kt_n_per_m * xi[i] + p.ct_n_s_per_m * xid);
  }

  // 5.7 and 7.2 contact velocities and slip; 7.5 inclinations.
  const double delta = in.delta_rad;
  double sin_delta = 0.0, cos_delta = 1.0, tan_delta = 0.0;
  SteerAngleTrig(delta, trig, &sin_delta, &cos_delta, &tan_delta);
  const double vy_f = v + p.lf_m * r;
  const double vy_r = v - p.lr_m * r;
  const WheelArray vx = {speed + half_tf * r, speed - half_tf * r, speed + half_tr * r,
                         speed - half_tr * r};
  const WheelArray tan_alpha = {TanSlip(tan_delta, vy_f, vx[0], delta),
                                TanSlip(tan_delta, vy_f, vx[1], delta),
                                TanSlip(0.0, vy_r, vx[2], 0.0), TanSlip(0.0, vy_r, vx[3], 0.0)};
  const double cam = p.camber0_rad;
  const WheelArray eps = {-cam - p.kcf * phi, cam - p.kcf * phi, -cam - gam, cam - gam};

  // 7.3 to 7.6 tyre forces, then 6.3 (iv) and (v).
  WheelArray fy, mz, abar;
  CalspanTyres(p.tyre, fz, tan_alpha, eps, &fy, &mz, &abar);
  GeneralizedVector qt = GeneralizedVector::Zero();
  AddTyreForces(p, d, fz, fy, mz, cos_delta, sin_delta, &qt);
  const GeneralizedVector& qt0 = model.q_tyre0();
  for (int k = 0; k < kNumCoordinates; ++k) f[k] += qt[k] - qt0[k];
  if (fout != nullptr) *fout = f;
  if (xdot == nullptr) return;

  // 6.4 dw = M^-1 f: the coupled block (v, phi, theta, r) by its precomputed inverse, the
  // decoupled coordinates by division.
  const auto& bi = ModelAccess::BlockInverse(model);
  const double fb[4] = {f[0], f[2], f[3], f[4]};
  double wb[4];
  for (int row = 0; row < 4; ++row) {
    wb[row] = ((bi[row][0] * fb[0] + bi[row][1] * fb[1]) + bi[row][2] * fb[2]) + bi[row][3] * fb[3];
  }
  StateVector& dx = *xdot;
  double sin_psi = 0.0, cos_psi = 1.0;
  ::sincos(psi, &sin_psi, &cos_psi);
  dx[kY] = speed * sin_psi + v * cos_psi;
  dx[kZ] = zd;
  dx[kPhi] = phid;
  dx[kTheta] = thetad;
  dx[kPsi] = r;
  dx[kZ1] = z1d;
  dx[kZ2] = z2d;
  dx[kZ3] = z3d;
  dx[kGam] = gamd;
  dx[kV] = wb[0];
  dx[kZd] = f[1] * c.inv_ms;
  dx[kPhid] = wb[1];
  dx[kThetad] = wb[2];
  dx[kR] = wb[3];
  dx[kZ1d] = f[5] * c.inv_m1;
  dx[kZ2d] = f[6] * c.inv_m2;
  dx[kZ3d] = f[7] * c.inv_m3;
  dx[kGamd] = f[8] * c.inv_iax;
  dx[kX] = speed * cos_psi - v * sin_psi;

  if constexpr (kDetail != Detail::kNone) {
    Outputs& o = *out;
    o.vd = dx[kV];
    o.ay = dx[kV] + speed * r;
    o.phidd = dx[kPhid];
    o.ay_s = o.ay - d.h_s_m * o.phidd;
    o.az = dx[kZd];
    if constexpr (kDetail == Detail::kFull) o.beta_rad = std::atan2(v, speed);
    o.s1_m = s1;
    o.s2_m = s2;
    o.delta3_m = delta3;
    o.delta4_m = delta4;
    o.theta_b_rad = theta_b;
    const WheelArray vy = {vy_f, vy_f, vy_r, vy_r};
    for (int i = 0; i < kNumWheels; ++i) {
      o.xi_m[i] = xi[i];
      o.fz_n[i] = fz[i];
      o.fy_n[i] = fy[i];
      if constexpr (kDetail == Detail::kFull) {
        o.alpha_rad[i] = (i < 2 ? delta : 0.0) - std::atan2(vy[i], vx[i]);
      }
      o.abar[i] = abar[i];
      o.mz_n_m[i] = mz[i];
      o.eps_rad[i] = eps[i];
    }
  }
}

bool AllFinite(const VehicleParams& p) {
  const double values[] = {p.ms_kg,
                           p.m1_kg,
                           p.m2_kg,
                           p.m3_kg,
                           p.ix_kg_m2,
                           p.iy_kg_m2,
                           p.iz_kg_m2,
                           p.ixy_kg_m2,
                           p.ixz_kg_m2,
                           p.iyz_kg_m2,
                           p.iax_kg_m2,
                           p.hcg_m,
                           p.hf_m,
                           p.hr_m,
                           p.lf_m,
                           p.lr_m,
                           p.tf_m,
                           p.tr_m,
                           p.ts_m,
                           p.tw_m,
                           p.lp_m,
                           p.lpp_m,
                           p.tk_m,
                           p.td_m,
                           p.omega_rad,
                           p.kf_n_per_m,
                           p.kr_n_per_m,
                           p.cf_n_s_per_m,
                           p.cr_n_s_per_m,
                           p.ktf_n_m_per_rad,
                           p.kt_n_per_m,
                           p.ct_n_s_per_m,
                           p.g_m_per_s2,
                           p.camber0_rad,
                           p.kcf,
                           p.steering_ratio,
                           p.tyre.a0_n_per_rad,
                           p.tyre.a1_per_rad,
                           p.tyre.a2_n,
                           p.tyre.mu0,
                           p.tyre.sn,
                           p.tyre.cgam_per_rad,
                           p.tyre.tp0_m};
  return std::all_of(std::begin(values), std::end(values),
                     [](double value) { return std::isfinite(value); });
}

}  // namespace

std::optional<Model> Model::Create(const VehicleParams& p, double speed_mps, ModelError* error) {
  auto fail = [error](const char* key, const char* reason) -> std::optional<Model> {
    if (error != nullptr) *error = ModelError{key, reason};
    return std::nullopt;
  };
  if (!AllFinite(p)) return fail("vehicle", "a parameter is not finite");
  if (!std::isfinite(speed_mps) || speed_mps < 0.0) return fail("speed_mps", "must be >= 0");
  // Divisors of the model: a zero here would put inf/NaN into every evaluation.
  if (!(p.ms_kg > 0.0)) return fail("ms_kg", "must be > 0");
  if (!(p.m1_kg > 0.0)) return fail("m1_kg", "must be > 0");
  if (!(p.m2_kg > 0.0)) return fail("m2_kg", "must be > 0");
  if (!(p.m3_kg > 0.0)) return fail("m3_kg", "must be > 0");
  if (!(p.iax_kg_m2 > 0.0)) return fail("iax_kg_m2", "must be > 0");
  if (!(p.tw_m > 0.0)) return fail("tw_m", "must be > 0");
  if (!(p.lpp_m > 0.0)) return fail("lpp_m", "must be > 0");
  if (!(p.tf_m > 0.0)) return fail("tf_m", "must be > 0");
  if (!(p.lf_m + p.lr_m > 0.0)) return fail("lf_m", "wheelbase lf + lr must be > 0");
  if (!(p.tyre.a2_n > 0.0)) return fail("a2_lbf", "Calspan A2 must be > 0");

  Model m;
  m.params_ = p;
  m.speed_mps_ = speed_mps;

  // docs/model.md 3.2.
  DerivedQuantities& d = m.derived_;
  d.wheelbase_m = p.lf_m + p.lr_m;
  d.h_rc_m = (p.hf_m * p.lr_m + p.hr_m * p.lf_m) / d.wheelbase_m;
  d.h_s_m = p.hcg_m - d.h_rc_m;
  d.motion_ratio = p.ts_m / p.tw_m;
  d.k_wf_n_per_m = p.kf_n_per_m * d.motion_ratio * d.motion_ratio;
  d.c_wf_n_s_per_m = p.cf_n_s_per_m * d.motion_ratio * d.motion_ratio;
  d.rho_b = (p.lp_m / 2.0 - (p.tf_m / 2.0 - p.tw_m)) / p.tw_m;
  d.k_b_n_per_m = p.ktf_n_m_per_rad * (d.rho_b / p.lpp_m) * (d.rho_b / p.lpp_m);
  d.kappa_f = 2.0 * p.hf_m / p.tf_m;
  d.mt_kg = p.ms_kg + p.m1_kg + p.m2_kg + p.m3_kg;
  d.e_u_kg_m = (p.m1_kg + p.m2_kg) * p.lf_m - p.m3_kg * p.lr_m;
  d.izp_kg_m2 =
      (p.m1_kg + p.m2_kg) * (p.lf_m * p.lf_m + p.tf_m * p.tf_m / 4.0) + p.m3_kg * p.lr_m * p.lr_m;
  d.ixs_kg_m2 = p.ix_kg_m2 + p.ms_kg * d.h_s_m * d.h_s_m;
  d.fz0_front_n = p.ms_kg * p.g_m_per_s2 * p.lr_m / (2.0 * d.wheelbase_m) + p.m1_kg * p.g_m_per_s2;
  d.fz0_rear_n =
      p.ms_kg * p.g_m_per_s2 * p.lf_m / (2.0 * d.wheelbase_m) + p.m3_kg * p.g_m_per_s2 / 2.0;
  d.cr_eff_n_s_per_m = p.cr_n_s_per_m * std::cos(p.omega_rad) * std::cos(p.omega_rad);
  d.mu = p.tyre.sn * p.tyre.mu0;
  // Axle weights over axle cornering stiffnesses (two tyres each, at the static loads).
  d.understeer_rad_per_g = d.fz0_front_n / CorneringStiffness(p.tyre, d.fz0_front_n) -
                           d.fz0_rear_n / CorneringStiffness(p.tyre, d.fz0_rear_n);

  Coefficients& c = m.coef_;
  c.mt_v = d.mt_kg * speed_mps;
  c.roll_gravity = p.ms_kg * p.g_m_per_s2 * d.h_s_m;
  c.ms_hs_v = p.ms_kg * d.h_s_m * speed_mps;
  c.e_u_v = d.e_u_kg_m * speed_mps;
  c.arb_ratio = d.rho_b / p.lpp_m;
  c.arb_gain = p.ktf_n_m_per_rad * d.rho_b / p.lpp_m;
  c.inv_ms = 1.0 / p.ms_kg;
  c.inv_m1 = 1.0 / p.m1_kg;
  c.inv_m2 = 1.0 / p.m2_kg;
  c.inv_m3 = 1.0 / p.m3_kg;
  c.inv_iax = 1.0 / p.iax_kg_m2;

  // docs/model.md 6.2: the constant symmetric mass matrix, in the order of w.
  MassMatrix& mm = m.mass_;
  const double ms_hs = p.ms_kg * d.h_s_m;
  mm(0, 0) = d.mt_kg;
  mm(0, 2) = mm(2, 0) = -ms_hs;
  mm(0, 4) = mm(4, 0) = d.e_u_kg_m;
  mm(1, 1) = p.ms_kg;
  mm(2, 2) = d.ixs_kg_m2;
  mm(2, 3) = mm(3, 2) = -p.ixy_kg_m2;
  mm(2, 4) = mm(4, 2) = -p.ixz_kg_m2;
  mm(3, 3) = p.iy_kg_m2;
  mm(3, 4) = mm(4, 3) = -p.iyz_kg_m2;
  mm(4, 4) = p.iz_kg_m2 + d.izp_kg_m2;
  mm(5, 5) = p.m1_kg;
  mm(6, 6) = p.m2_kg;
  mm(7, 7) = p.m3_kg;
  mm(8, 8) = p.iax_kg_m2;
  const Eigen::LLT<MassMatrix> llt(mm);
  if (llt.info() != Eigen::Success) {
    return fail("mass_matrix",
                "not positive definite (check ix/iy/iz, ixy/ixz/iyz and the masses)");
  }
  // Factor once: the inverse of the coupled block, from the Cholesky factor.
  const MassMatrix inv = llt.solve(MassMatrix::Identity());
  const int block[4] = {0, 2, 3, 4};
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) m.block_inverse_[row][col] = inv(block[row], block[col]);
  }

  // docs/model.md 6.3 (v): Q_tyre at x = 0, delta = 0, u = ud = 0 (zero slip, static camber).
  WheelArray fz, fy, mz;
  const double cam = p.camber0_rad;
  const WheelArray eps = {-cam, cam, -cam, cam};
  for (int i = 0; i < kNumWheels; ++i) {
    fz[i] = m.static_load_n(i);
    const TyreForces t = CalspanTyre(p.tyre, fz[i], 0.0, eps[i]);
    fy[i] = t.fy_n;
    mz[i] = t.mz_n_m;
  }
  AddTyreForces(p, d, fz, fy, mz, 1.0, 0.0, &m.q_tyre0_);
  return m;
}

void CalcGeneralizedForces(const Model& model, const StateVector& x, const Inputs& inputs,
                           GeneralizedVector* f) {
  Evaluate<Detail::kNone>(model, x, inputs, f, nullptr, nullptr, nullptr);
}

void CalcTimeDerivatives(const Model& model, const StateVector& x, const Inputs& inputs,
                         StateVector* xdot, SteerTrig* trig) {
  Evaluate<Detail::kNone>(model, x, inputs, nullptr, xdot, nullptr, trig);
}

void CalcOutputs(const Model& model, const StateVector& x, const Inputs& inputs, Outputs* out) {
  StateVector xdot;
  Evaluate<Detail::kFull>(model, x, inputs, nullptr, &xdot, out, nullptr);
}

void CalcTimeDerivativesAndOutputs(const Model& model, const StateVector& x, const Inputs& inputs,
                                   StateVector* xdot, Outputs* out, bool slip_angles,
                                   SteerTrig* trig) {
  if (slip_angles) {
    Evaluate<Detail::kFull>(model, x, inputs, nullptr, xdot, out, trig);
  } else {
    Evaluate<Detail::kCore>(model, x, inputs, nullptr, xdot, out, trig);
  }
}

}  // namespace roadrig::plant
