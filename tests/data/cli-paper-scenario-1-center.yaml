# Paper scenario 1 with K measured centre to centre, which reproduces the published 20.4684.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10, 0]
    peak: 1.0
    decay: 0.02
risk_distance: center
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4.0
  radius_m: 2.7
  max_heading_deg: 45
  curvature_model: paper
optimizer: {algorithm: iga, population: 100, generations: 200, local_radius_m: 0.2, seed: 1}
