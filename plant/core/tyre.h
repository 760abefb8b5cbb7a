#pragma once
// Calspan tyre of docs/model.md 7.3 to 7.6 (D13 to D17) as its own unit: pure functions, real-time
// safe (no allocation, no I/O, no exceptions).

#include <algorithm>
#include <bit>
#include <cmath>

#include "params.h"
#include "state.h"

namespace roadrig::plant {

/// Lateral response of one tyre. Forces in N, moments in N m, in the wheel frame.
struct TyreForces {
  double c_n_per_rad = 0.0;  ///< cornering stiffness C(Fz), clamped at 0 (docs/model.md 7.3)
  double abar = 0.0;         ///< normalized slip (docs/model.md 7.4); 0 when the guards apply
  double fy_n = 0.0;         ///< total lateral force, camber thrust included, after the clamp
  double mz_n_m = 0.0;       ///< aligning moment (docs/model.md 7.6)
};

/// Calspan cornering stiffness C(Fz) = max(0, A0 + A1 Fz - (A1/A2) Fz^2) [N/rad]
/// (docs/model.md 7.3).
inline double CorneringStiffness(const TyreParams& tyre, double fz_n) {
  const double c =
      tyre.a0_n_per_rad + tyre.a1_per_rad * fz_n - (tyre.a1_per_rad / tyre.a2_n) * (fz_n * fz_n);
  return std::max(0.0, c);
}

/// Normalized saturation curve f(abar) of docs/model.md 7.4: the Fiala/brush curve, f(+-3) = +-1
/// with zero slope, sign(abar) beyond.
inline double SaturationCurve(double abar) {
  const double mag = std::abs(abar);
  if (mag > 3.0) return abar > 0.0 ? 1.0 : -1.0;
  // Integer powers by multiplication: pow() would be the costliest call of the RHS
  // (docs/performance.md), and x*x*x is exact to the same rounding here.
  return abar - abar * mag / 3.0 + abar * abar * abar / 27.0;
}

/// Lateral force and aligning moment of one tyre (docs/model.md 7.4 to 7.6).
/// fz_n: normal load; tan_alpha: tangent of the slip angle (sign of docs/model.md 2.1); eps_rad:
/// wheel inclination (D16). Guards of docs/model.md 7.4: with Fz <= 0 or mu <= 0 there is no slip
/// force and no moment, and an airborne wheel (Fz <= 0) carries no lateral force at all. Inline: it
/// runs four times in every RHS evaluation.
inline TyreForces CalspanTyre(const TyreParams& tyre, double fz_n, double tan_alpha,
                              double eps_rad) {
  TyreForces out;
  if (fz_n <= 0.0) return out;  // airborne: no lateral force or moment (D24)
  out.c_n_per_rad = CorneringStiffness(tyre, fz_n);
  const double mu = tyre.sn * tyre.mu0;
  const double fy_cam = tyre.cgam_per_rad * fz_n * eps_rad;  // docs/model.md 7.5
  double fy_slip = 0.0;
  if (mu > 0.0) {
    const double mu_fz = mu * fz_n;
    out.abar = out.c_n_per_rad * tan_alpha / mu_fz;  // D14
    fy_slip = mu_fz * SaturationCurve(out.abar);
    // Brush-model trail with lambda = abar/3 (docs/model.md 7.6, D17).
    const double lambda = out.abar / 3.0;
    const double rest = 1.0 - std::abs(lambda);
    if (rest > 0.0) out.mz_n_m = -3.0 * tyre.tp0_m * mu_fz * lambda * (rest * rest * rest);
  }
  const double limit = std::max(0.0, mu * fz_n);
  out.fy_n = std::clamp(fy_slip + fy_cam, -limit, limit);
  return out;
}

}  // namespace roadrig::plant

namespace roadrig::plant {

/// The four tyres of one evaluation at once, two lanes at a time (SSE2, part of every x86-64):
/// exactly CalspanTyre's operations in CalspanTyre's order on each lane, its branches as
/// selections, so that each lane's result has CalspanTyre's bits (tests/plant/core/tyre_test.cc
/// holds them equal, guards and saturation included). Half the divisions' issue slots of four
/// scalar calls; with mu <= 0 (no slip force) it is the scalar CalspanTyre.
inline void CalspanTyres(const TyreParams& tyre, const WheelArray& fz_n,
                         const WheelArray& tan_alpha, const WheelArray& eps_rad, WheelArray* fy_n,
                         WheelArray* mz_n_m, WheelArray* abar) {
  const double mu = tyre.sn * tyre.mu0;
  if (!(mu > 0.0)) {
    for (int i = 0; i < kNumWheels; ++i) {
      const TyreForces t = CalspanTyre(tyre, fz_n[i], tan_alpha[i], eps_rad[i]);
      (*fy_n)[i] = t.fy_n;
      (*mz_n_m)[i] = t.mz_n_m;
      (*abar)[i] = t.abar;
    }
    return;
  }
  using V = double __attribute__((vector_size(16)));
  using M = long long __attribute__((vector_size(16)));
  const V zero = {0.0, 0.0};
  const V one = {1.0, 1.0};
  const V three = {3.0, 3.0};
  const double a1_over_a2 = tyre.a1_per_rad / tyre.a2_n;
  const M magnitude_bits = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
  for (int pair = 0; pair < kNumWheels; pair += 2) {
    const V fz = {fz_n[pair], fz_n[pair + 1]};
    const V tan = {tan_alpha[pair], tan_alpha[pair + 1]};
    const V eps = {eps_rad[pair], eps_rad[pair + 1]};
    // CorneringStiffness: max(0, (A0 + A1 Fz) - (A1/A2) Fz^2).
    const V c_raw = (tyre.a0_n_per_rad + tyre.a1_per_rad * fz) - a1_over_a2 * (fz * fz);
    const V c = (zero < c_raw) ? c_raw : zero;
    const V fy_cam = (tyre.cgam_per_rad * fz) * eps;
    const V mu_fz = mu * fz;
    const V ab = (c * tan) / mu_fz;
    // SaturationCurve.
    const V mag = std::bit_cast<V>(std::bit_cast<M>(ab) & magnitude_bits);
    const V poly = (ab - (ab * mag) / 3.0) + ((ab * ab) * ab) / 27.0;
    const V sign = (ab > zero) ? one : -one;
    const V curve = (mag > three) ? sign : poly;
    const V fy_slip = mu_fz * curve;
    // Trail.
    const V lambda = ab / 3.0;
    const V rest = 1.0 - std::bit_cast<V>(std::bit_cast<M>(lambda) & magnitude_bits);
    const V mz_raw = (((-3.0 * tyre.tp0_m) * mu_fz) * lambda) * ((rest * rest) * rest);
    const V mz = (rest > zero) ? mz_raw : zero;
    // Clamp to the friction limit.
    const V limit = (zero < mu * fz) ? mu * fz : zero;
    const V total = fy_slip + fy_cam;
    const V neg_limit = -limit;
    const V fy = (total < neg_limit) ? neg_limit : ((limit < total) ? limit : total);
    // Airborne (Fz <= 0): no force, no moment, no slip.
    const M airborne = fz <= zero;
    for (int lane = 0; lane < 2; ++lane) {
      const bool off = airborne[lane] != 0;
      (*fy_n)[pair + lane] = off ? 0.0 : fy[lane];
      (*mz_n_m)[pair + lane] = off ? 0.0 : mz[lane];
      (*abar)[pair + lane] = off ? 0.0 : ab[lane];
    }
  }
}

}  // namespace roadrig::plant
