name: cut
vehicle: ../../../scenarios/vehicles/paper_table1.yaml
speed_mps: 30
steering:
  type: step
  delta0_