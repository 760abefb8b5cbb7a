#include "plant/core/tyre.h"

#include <algorithm>
#include <cmath>

namespace roadrig::plant {

double CorneringStiffness(const TyreParams& tyre, double fz_n) {
  const double c =
      tyre.a0_n_per_rad + tyre.a1_per_rad * fz_n - (tyre.a1_per_rad / tyre.a2_n) * (fz_n * fz_n);
  return std::max(0.0, c);
}

double SaturationCurve(double abar) {
  const double mag = std::abs(abar);
  if (mag > 3.0) return abar > 0.0 ? 1.0 : -1.0;
  // Integer powers by multiplication: pow() was the costliest call of the RHS
  // (PERFORMANCE_NOTES.md), and x*x*x is exact to the same rounding here.
  return abar - abar * mag / 3.0 + abar * abar * abar / 27.0;
}

TyreForces CalspanTyre(const TyreParams& tyre, double fz_n, double tan_alpha, double eps_rad) {
  TyreForces out;
  if (fz_n <= 0.0) return out;  // airborne: no lateral force or moment (D24)
  out.c_n_per_rad = CorneringStiffness(tyre, fz_n);
  const double mu = tyre.sn * tyre.mu0;
  const double fy_cam = tyre.cgam_per_rad * fz_n * eps_rad;  // MODEL.md 7.5
  double fy_slip = 0.0;
  if (mu > 0.0) {
    const double mu_fz = mu * fz_n;
    out.abar = out.c_n_per_rad * tan_alpha / mu_fz;  // D14
    fy_slip = mu_fz * SaturationCurve(out.abar);
    // Brush-model trail with lambda = abar/3 (MODEL.md 7.6, D17).
    const double lambda = out.abar / 3.0;
    const double rest = 1.0 - std::abs(lambda);
    if (rest > 0.0) out.mz_n_m = -3.0 * tyre.tp0_m * mu_fz * lambda * (rest * rest * rest);
  }
  const double limit = std::max(0.0, mu * fz_n);
  out.fy_n = std::clamp(fy_slip + fy_cam, -limit, limit);
  return out;
}

}  // namespace roadrig::plant
