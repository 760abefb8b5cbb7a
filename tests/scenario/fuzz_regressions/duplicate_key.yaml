name: dup
vehicle: ../../../scenarios/vehicles/paper_table1.yaml
speed_mps: 10
duration_s: 1
speed_mps: 30
steering:
  type: none
road:
  type: smooth
