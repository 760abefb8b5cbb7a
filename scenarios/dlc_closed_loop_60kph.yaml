# The ISO 3888-1 double lane change (docs/model.md 8.4) driven by the closed-loop path follower at
# 60 km/h, the driver seeing the state one exchange step late (docs/model.md 10).
name: dlc_closed_loop_60kph
description: ISO 3888-1 double lane change, closed-loop path follower, 60 km/h
vehicle: vehicles/paper_table1.yaml
speed_mps: 16.666666666666668   # 60 km/h
duration_s: 8.5
integrator: rk4
integration_step_ms: 0.5
exchange_step_ms: 1
output_interval_ms: 10
inputs: sampled
seed: 1
steering:
  type: path_follower
  path: iso3888
  vehicle_width_m: 1.70     # b of docs/model.md 8.4 (assumption)
  preview_s: 0.15          # curvature feed-forward taken V*0.15 s ahead
  bandwidth_rad_per_s: 2.2 # lateral-error loop: natural frequency
  damping: 2.5             # and damping ratio (overdamped: no weave)
  max_delta_deg: 20        # road-wheel angle limit
road:
  type: smooth
