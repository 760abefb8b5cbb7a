# docs/model.md 12.1, scenario 'lc': one-period sine lane change 2 deg, 2 s, at 90 km/h (Sec 5, Figs 4-12)
name: lc
description: "one-period sine lane change 2 deg, 2 s, at 90 km/h (Sec 5, Figs 4-12)"
vehicle: ../vehicles/paper_table1.yaml
speed_mps: 25          # 90 km/h
duration_s: 8
integrator: rk4
integration_step_ms: 0.5
exchange_step_ms: 1
output_interval_ms: 10
inputs: sampled
seed: 1
steering:
  type: sine
  amplitude_deg: 2.0
  t0_s: 0.5
  period_s: 2.0
road:
  type: smooth
