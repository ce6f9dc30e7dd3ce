# riskpath suite scenario corridor-008 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (9.533141, 0.26383) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.533141, 0.26383]
    peak: 0.245201
    decay: 0.0086348
risk_distance: edge
corridor: {left_m: 2.349773, right_m: 0.83045}
vehicle:
  wheelbase_m: 1.656261
  max_lateral_accel_g: 0.658111
  speed_mps: 12.086588
  radius_m: 0.833695
  max_heading_deg: 58.170632
  curvature_model: lateral_accel
