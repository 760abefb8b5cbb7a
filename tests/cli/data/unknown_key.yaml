# Vehicle parameters of docs/model.md 3.1 (Table P): the paper's Table 1 with the corrections of
# docs/model.md 13 (D7, D8, D13, D16). Units are in the key names; angles in degrees.
# Status codes of Table P: P = paper as printed, P* = paper with a units or typo correction,
# L = literature value, A = assumption.
name: paper_table1
description: Table 1 of the seed paper, as specified in docs/model.md 3.1

ms_kg: 850            # P   sprung mass
m1_kg: 40             # P   front-right wheel
m2_kg: 40             # P   front-left wheel
m3_kg: 71             # P   rear axle with both wheels
ix_kg_m2: 500         # P   sprung roll inertia about its CG
iy_kg_m2: 2460        # P   sprung pitch inertia
iz_kg_m2: 3200        # P   sprung yaw inertia
ixy_kg_m2: 0          # P
ixz_kg_m2: 150        # P   sign convention of docs/model.md 2.1 (D10)
iyz_kg_m2: 100        # P   makes the vehicle left/right asymmetric (docs/model.md 11.6)
iax_kg_m2: 70         # P   rear-axle roll inertia (D11)
hcg_m: 0.500          # P   sprung-CG height above ground
hf_m: 0.270           # P   front roll-centre height
hr_m: 0.270           # P   rear roll-centre height
lf_m: 1.300           # P   CG to front axle
lr_m: 1.500           # P   CG to rear axle
tf_m: 1.522           # P   front track
tr_m: 1.501           # P   rear track
ts_m: 0.500           # P   spring position on the lower arm, from the pivot
tw_m: 0.600           # P   lower-arm length
lp_m: 0.800           # P   ARB end-link spacing l' (D6)
lpp_m: 0.200          # P   ARB lever-arm length l'' (D6)
tk_m: 0.700           # P   rear springs at y = +-tk
td_m: 0.600           # P   rear dampers at y = +-td
omega_deg: 2          # P   rear damper inclination from vertical (D9)
kf_n_per_mm: 20000     # P   front spring rate
kr_n_per_m: 20000     # P   rear spring rate
cf_n_s_per_m: 2000    # P   front damper rate
cr_n_s_per_m: 1500    # P   rear damper rate
ktf_n_m_per_rad: 2000 # P*  ARB torsional stiffness; the paper prints "kN.Rad/m" (D7)
kt_n_per_m: 175500    # P*  tyre vertical stiffness; the paper prints "175500 kN/m" (D8)
ct_n_s_per_m: 200     # P   tyre vertical damping
g_m_per_s2: 9.81      # P
camber0_deg: -1       # P*  static camber, all wheels, negative = top inward (D16)
kcf: 0.8              # A   front roll-camber coefficient (D16)
steering_ratio: 16    # A   reporting only: the model input is the road-wheel angle
a0_lbf_per_rad: 914.02  # L Calspan A0 (D13), converted with 1 lbf = 4.4482216152605 N
a1_per_rad: 12.9      # L   Calspan A1
a2_lbf: 2028.24       # L   Calspan A2
mu0: 0.85             # L   peak lateral friction, dry asphalt (D13)
sn: 1.0               # A   surface factor, mu = sn*mu0 (D14)
cgam_per_rad: 1.0     # A   camber thrust per unit load (D16)
tp0_m: 0.030          # A   pneumatic trail at zero slip (D17)
