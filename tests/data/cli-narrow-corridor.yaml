# Paper scenario 1 in a 0.5 m corridor: no path can clear the 2.7 m vehicle circle, so no plan.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10, 0]
    peak: 1.0
    decay: 0.02
risk_distance: edge
corridor: {left_m: 0.5, right_m: 0.5}
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4.0
  radius_m: 2.7
  max_heading_deg: 45
  curvature_model: paper
optimizer: {algorithm: iga, population: 100, generations: 200, local_radius_m: 0.2, seed: 1}
