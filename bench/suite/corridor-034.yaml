# riskpath suite scenario corridor-034 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (36.719859, -1.119551) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [36.719859, -1.119551]
    peak: 0.273516
    decay: 0.3657651
risk_distance: edge
corridor: {left_m: 6.031208, right_m: 0}
vehicle:
  wheelbase_m: 2.324461
  max_lateral_accel_g: 0.381248
  speed_mps: 12.782016
  radius_m: 1.297304
  max_heading_deg: 29.308626
  curvature_model: paper
