# riskpath suite scenario corridor-010 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (47.419638, 2.835602) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [47.419638, 2.835602]
    peak: 4.441564
    decay: 0.0244421
risk_distance: edge
corridor: {left_m: 7.081615, right_m: 0}
vehicle:
  wheelbase_m: 2.504383
  max_lateral_accel_g: 0.713129
  speed_mps: 3.640204
  radius_m: 0.629797
  max_heading_deg: 24.012089
  curvature_model: lateral_accel
