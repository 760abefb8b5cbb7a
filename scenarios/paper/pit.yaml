# docs/model.md 12.1, scenario 'pit': pit 0.05 m deep under the right wheels at 54 km/h (Figs 13-15)
name: pit
description: "pit 0.05 m deep under the right wheels at 54 km/h (Figs 13-15)"
vehicle: ../vehicles/paper_table1.yaml
speed_mps: 15          # 54 km/h
duration_s: 5
integrator: rk4
integration_step_ms: 0.5
exchange_step_ms: 1
output_interval_ms: 10
inputs: sampled
seed: 1
steering:
  type: none
road:
  type: pit
  side: right
  entry_s: 0.50037     # off every time grid (docs/model.md 8.2)
  depth_m: 0.05
  ramp_m: 1.5
  flat_m: 4.5
  form: distance
