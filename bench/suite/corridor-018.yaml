# riskpath suite scenario corridor-018 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (33.428128, -0.088623) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [33.428128, -0.088623]
    peak: 1.295351
    decay: 0.0266042
risk_distance: edge
corridor: {left_m: 0, right_m: 14.0447}
vehicle:
  wheelbase_m: 3.828517
  max_lateral_accel_g: 0.127705
  speed_mps: 9.795745
  radius_m: 1.453295
  max_heading_deg: 38.18342
  curvature_model: paper
