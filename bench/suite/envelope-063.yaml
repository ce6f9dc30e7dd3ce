# riskpath suite scenario envelope-063 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (4.508069, -7.432538) m; the best-known value is in best_known.json.
frame: local
start: [-148.538262, 24.794413]
heading_deg: 164.020626
risks:
  - position: [-150.82603, 33.180797]
    peak: 1.999425
    decay: 0.0858415
risk_distance: edge
vehicle:
  wheelbase_m: 2.451605
  max_lateral_accel_g: 0.24363
  speed_mps: 2.214909
  radius_m: 1.953075
  max_heading_deg: 20.62591
  curvature_model: lateral_accel
