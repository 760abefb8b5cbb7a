#pragma once
// Calspan tyre of docs/model.md 7.3 to 7.6 (D13 to D17) as its own unit: pure functions, real-time
// safe (no allocation, no I/O, no exceptions).

#include <algorithm>
#include <cmath>

#include "plant/core/params.h"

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
  // Integer powers by multiplication: pow() was the costliest call of the RHS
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
