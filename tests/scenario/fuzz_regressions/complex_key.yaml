# docs/model.md 12.1, scenario 'step': step steer 1 deg at 108 km/h on a smooth road (Sec 5, Figs 4-12)
name: step
description: "step steer 1 deg at 108 km/h on a smooth road (Sec 5, Figs 4-12)"
vehicle: ../../../scenarios/vehicles/paper_table1.yaml
speed_mps: 30          # 108 km/h
duration_s: 6
integrator: rk4
integration_step_ms: 0.5
? exchange_step_ms: 1
output_interval_ms: 10
inputs: sampled
seed: 1
steering:
  type: step
  delta0_deg: 1.0
  t0_s: 0.5
  ramp_s: 0.15
road:
  type: smooth
