# riskpath suite scenario corridor-007 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (18.359544, -2.929798) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [18.359544, -2.929798]
    peak: 2.340155
    decay: 0.2667823
risk_distance: edge
corridor: {left_m: 25.413146, right_m: 13.273527}
vehicle:
  wheelbase_m: 2.140194
  max_lateral_accel_g: 0.4171
  speed_mps: 9.681256
  radius_m: 2.192311
  max_heading_deg: 45.44468
  curvature_model: lateral_accel
