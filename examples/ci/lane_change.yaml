# The scenario a controller is tested on in CI (docs/ci.md): the ISO 3888-1 double lane change at
# 60 km/h, the controller in the driver's role; what it must achieve is the expect block.
name: ci_lane_change
description: ISO 3888-1 double lane change, closed-loop path follower, 60 km/h
vehicle: ../../scenarios/vehicles/paper_table1.yaml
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
# Judged at the end of the run (roadrig check): each with its value, exit 1 when one fails.
# Not part of the parameter hash: a tighter bound does not make another run.
expect:
  lane_kept: true                 # every trace row inside the ISO 3888-1 gates
  max_ay_m_per_s2: {max: 6}       # lateral acceleration at the centre of mass
  max_roll_deg: {max: 2.5}
  recording_complete: true        # every step recorded, trace.csv whole
  held_steps: {max: 0}            # the plant never waited in vain for a command
  deadline_misses: {max: 0}       # real time: every step on time
