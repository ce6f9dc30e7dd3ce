# riskpath suite scenario corridor-002 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (48.354768, -4.34865) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [48.354768, -4.34865]
    peak: 0.400863
    decay: 0.3364985
risk_distance: edge
corridor: {left_m: 2.3769, right_m: 0}
vehicle:
  wheelbase_m: 2.005275
  max_lateral_accel_g: 0.494418
  speed_mps: 11.707922
  radius_m: 1.92196
  max_heading_deg: 35.957377
  curvature_model: lateral_accel
