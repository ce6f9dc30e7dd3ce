# riskpath suite scenario corridor-035 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (15.298186, -5.64411) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [15.298186, -5.64411]
    peak: 0.142499
    decay: 0.0132148
risk_distance: edge
corridor: {left_m: 24.756568, right_m: 10.45756}
vehicle:
  wheelbase_m: 2.608214
  max_lateral_accel_g: 0.263533
  speed_mps: 8.06571
  radius_m: 2.270549
  max_heading_deg: 42.548089
  curvature_model: lateral_accel
