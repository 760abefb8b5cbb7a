#pragma once
// Vehicle parameters of docs/model.md 3.1 (Table P), in SI units. Plain data: no defaults live in
// code, every value comes from a parameter file (scenarios/vehicles/paper_table1.yaml) through
// plant/config, so that no physics constant is typed into a .cc file.

namespace roadrig::plant {

/// Calspan tyre coefficients and friction (docs/model.md 7, D13 to D17). SI units.
struct TyreParams {
  double a0_n_per_rad = 0.0;  ///< Calspan A0 [N/rad]
  double a1_per_rad = 0.0;    ///< Calspan A1 [1/rad]
  double a2_n = 0.0;          ///< Calspan A2 [N]
  double mu0 = 0.0;           ///< peak lateral friction [-]
  double sn = 0.0;            ///< surface (skid-number) factor; mu = sn*mu0 [-]
  double cgam_per_rad = 0.0;  ///< camber thrust per unit load and radian [1/rad]
  double tp0_m = 0.0;         ///< pneumatic trail at zero slip [m]
};

/// Table P of docs/model.md 3.1. Symbols as in docs/model.md; units in the member names; angles in
/// rad.
struct VehicleParams {
  // Masses and inertias.
  double ms_kg = 0.0;      ///< sprung mass
  double m1_kg = 0.0;      ///< front-right wheel (unsprung) mass
  double m2_kg = 0.0;      ///< front-left wheel (unsprung) mass
  double m3_kg = 0.0;      ///< rear axle with both wheels
  double ix_kg_m2 = 0.0;   ///< sprung roll inertia about its CG
  double iy_kg_m2 = 0.0;   ///< sprung pitch inertia about its CG
  double iz_kg_m2 = 0.0;   ///< sprung yaw inertia about its CG
  double ixy_kg_m2 = 0.0;  ///< product of inertia, integral(x y dm) (D10)
  double ixz_kg_m2 = 0.0;  ///< product of inertia, integral(x z dm) (D10)
  double iyz_kg_m2 = 0.0;  ///< product of inertia, integral(y z dm) (D10)
  double iax_kg_m2 = 0.0;  ///< rear-axle roll inertia about its centre (D11)
  // Geometry.
  double hcg_m = 0.0;      ///< sprung-CG height above ground
  double hf_m = 0.0;       ///< front roll-centre height
  double hr_m = 0.0;       ///< rear roll-centre height
  double lf_m = 0.0;       ///< sprung CG to front axle
  double lr_m = 0.0;       ///< sprung CG to rear axle
  double tf_m = 0.0;       ///< front track
  double tr_m = 0.0;       ///< rear track
  double ts_m = 0.0;       ///< front spring position on the lower arm, from the pivot
  double tw_m = 0.0;       ///< front lower-arm length
  double lp_m = 0.0;       ///< ARB end-link lateral spacing l' (D6)
  double lpp_m = 0.0;      ///< ARB lever-arm length l'' (D6)
  double tk_m = 0.0;       ///< rear springs at y = +-tk
  double td_m = 0.0;       ///< rear dampers at y = +-td
  double omega_rad = 0.0;  ///< rear damper inclination from vertical (D9)
  // Suspension and tyre vertical rates.
  double kf_n_per_m = 0.0;       ///< front spring rate (at the spring)
  double kr_n_per_m = 0.0;       ///< rear spring rate
  double cf_n_s_per_m = 0.0;     ///< front damper rate (at the damper)
  double cr_n_s_per_m = 0.0;     ///< rear damper rate
  double ktf_n_m_per_rad = 0.0;  ///< front anti-roll-bar torsional stiffness (D7)
  double kt_n_per_m = 0.0;       ///< tyre vertical stiffness (D8)
  double ct_n_s_per_m = 0.0;     ///< tyre vertical damping
  // Environment, wheel alignment, tyre.
  double g_m_per_s2 = 0.0;      ///< gravitational acceleration
  double camber0_rad = 0.0;     ///< static camber, all wheels, negative = top inward (D16)
  double kcf = 0.0;             ///< front roll-camber coefficient (D16)
  double steering_ratio = 0.0;  ///< steering-wheel / road-wheel angle, for reporting only
  TyreParams tyre;
};

}  // namespace roadrig::plant
