name: anchors
vehicle: &v ../../../scenarios/vehicles/paper_table1.yaml
speed_mps: *v
duration_s: [1, {2: 3}]
