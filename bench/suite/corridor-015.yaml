# riskpath suite scenario corridor-015 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (33.448251, -2.849878) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [33.448251, -2.849878]
    peak: 1.912262
    decay: 0.0073504
risk_distance: edge
corridor: {left_m: 10.187563, right_m: 23.150945}
vehicle:
  wheelbase_m: 1.364224
  max_lateral_accel_g: 0.521184
  speed_mps: 11.808173
  radius_m: 0.905992
  max_heading_deg: 53.990232
  curvature_model: lateral_accel
