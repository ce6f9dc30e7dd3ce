# riskpath suite scenario corridor-027 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (41.089349, -4.484106) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [41.089349, -4.484106]
    peak: 0.105418
    decay: 0.0239784
risk_distance: center
corridor: {left_m: 19.191385, right_m: 23.353678}
vehicle:
  wheelbase_m: 1.434745
  max_lateral_accel_g: 0.125184
  speed_mps: 13.543769
  radius_m: 0.632982
  max_heading_deg: 24.323313
  curvature_model: paper
