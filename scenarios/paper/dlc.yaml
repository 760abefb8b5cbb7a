# docs/model.md 12.1, scenario 'dlc': open-loop double lane change: the sine, a 1 s hold, the mirrored sine, at 90 km/h (extension)
name: dlc
description: "open-loop double lane change: the sine, a 1 s hold, the mirrored sine, at 90 km/h (extension)"
vehicle: ../vehicles/paper_table1.yaml
speed_mps: 25          # 90 km/h
duration_s: 10
integrator: rk4
integration_step_ms: 0.5
exchange_step_ms: 1
output_interval_ms: 10
inputs: sampled
seed: 1
steering:
  type: double_sine
  amplitude_deg: 2.0
  t0_s: 0.5
  period_s: 2.0
  hold_s: 1.0
road:
  type: smooth
