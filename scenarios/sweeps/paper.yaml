# The one-factor sweeps of docs/model.md 12.2: each varies one factor, everything else at the
# baseline of Table P (whose values sit in the middle of each range). The step steer, the lane
# change and the pit run for every value: 5 sweeps x 5 values x 3 scenarios = 75 cases.
name: paper
description: "docs/model.md 12.2: k_both, kf_only, kr_only, c_both, ktf"
scenarios: [../paper/step.yaml, ../paper/lc.yaml, ../paper/pit.yaml]
sweeps:
  - name: k_both
    set:
      vehicle.kf_n_per_m: [10000, 15000, 20000, 30000, 40000]
      vehicle.kr_n_per_m: [10000, 15000, 20000, 30000, 40000]
  - name: kf_only
    set:
      vehicle.kf_n_per_m: [10000, 15000, 20000, 30000, 40000]
  - name: kr_only
    set:
      vehicle.kr_n_per_m: [10000, 15000, 20000, 30000, 40000]
  - name: c_both   # (cf, cr) = s (2000, 1500) N s/m, s in {0.5, 0.75, 1.0, 1.5, 2.0}
    set:
      vehicle.cf_n_s_per_m: [1000, 1500, 2000, 3000, 4000]
      vehicle.cr_n_s_per_m: [750, 1125, 1500, 2250, 3000]
  - name: ktf
    set:
      vehicle.ktf_n_m_per_rad: [0, 1000, 2000, 4000, 8000]
