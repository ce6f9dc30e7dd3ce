# Paper scenario 1 (Xie et al., Drones 2025, §6) with g = 10 and the paper's curvature model.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10, 0]
    peak: 1.0
    decay: 0.02
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4.0
  radius_m: 2.7
  curvature_model: paper
optimizer: {algorithm: iga, population: 100, local_radius_m: 0.2, seed: 1}
