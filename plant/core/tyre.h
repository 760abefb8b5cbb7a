#pragma once
// Calspan tyre of MODEL.md 7.3 to 7.6 (D13 to D17) as its own unit: pure functions, real-time
// safe (no allocation, no I/O, no exceptions).

#include "plant/core/params.h"

namespace roadrig::plant {

/// Lateral response of one tyre. Forces in N, moments in N m, in the wheel frame.
struct TyreForces {
  double c_n_per_rad = 0.0;  ///< cornering stiffness C(Fz), clamped at 0 (MODEL.md 7.3)
  double abar = 0.0;         ///< normalized slip (MODEL.md 7.4); 0 when the guards apply
  double fy_n = 0.0;         ///< total lateral force, camber thrust included, after the clamp
  double mz_n_m = 0.0;       ///< aligning moment (MODEL.md 7.6)
};

/// Calspan cornering stiffness C(Fz) = max(0, A0 + A1 Fz - (A1/A2) Fz^2) [N/rad] (MODEL.md 7.3).
double CorneringStiffness(const TyreParams& tyre, double fz_n);

/// Normalized saturation curve f(abar) of MODEL.md 7.4: the Fiala/brush curve, f(+-3) = +-1 with
/// zero slope, sign(abar) beyond.
double SaturationCurve(double abar);

/// Lateral force and aligning moment of one tyre (MODEL.md 7.4 to 7.6).
/// fz_n: normal load; tan_alpha: tangent of the slip angle (sign of MODEL.md 2.1); eps_rad: wheel
/// inclination (D16). Guards of MODEL.md 7.4: with Fz <= 0 or mu <= 0 there is no slip force and
/// no moment, and an airborne wheel (Fz <= 0) carries no lateral force at all.
TyreForces CalspanTyre(const TyreParams& tyre, double fz_n, double tan_alpha, double eps_rad);

}  // namespace roadrig::plant
