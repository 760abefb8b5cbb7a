# docs/model.md 12.1, scenario 'random_B': ISO 8608 class B random road, seed 1, 100 bands, at 90 km/h (Sec 3.2)
name: random_B
description: "ISO 8608 class B random road, seed 1, 100 bands, at 90 km/h (Sec 3.2)"
vehicle: ../vehicles/paper_table1.yaml
speed_mps: 25          # 90 km/h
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
  type: random
  class: B
  bands: 100
