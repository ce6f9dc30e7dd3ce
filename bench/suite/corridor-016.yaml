# riskpath suite scenario corridor-016 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (29.489887, 3.493351) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [29.489887, 3.493351]
    peak: 0.115972
    decay: 0.009356
risk_distance: edge
corridor: {left_m: 0.087508, right_m: 1.276571}
vehicle:
  wheelbase_m: 2.015039
  max_lateral_accel_g: 0.725575
  speed_mps: 11.482108
  radius_m: 1.519124
  max_heading_deg: 36.853159
  curvature_model: lateral_accel
