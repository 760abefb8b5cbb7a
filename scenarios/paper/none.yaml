# docs/model.md 12.1, scenario 'none': straight running on a smooth road: static equilibrium (Sec 4.1, docs/model.md 11.1)
name: none
description: "straight running on a smooth road: static equilibrium (Sec 4.1, docs/model.md 11.1)"
vehicle: ../vehicles/paper_table1.yaml
speed_mps: 30
duration_s: 10
integrator: rk4
integration_step_ms: 0.5
exchange_step_ms: 1
output_interval_ms: 10
inputs: sampled
seed: 1
steering:
  type: none
road:
  type: smooth
