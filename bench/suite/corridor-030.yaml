# riskpath suite scenario corridor-030 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (9.518001, 3.442164) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.518001, 3.442164]
    peak: 5.034587
    decay: 0.0074787
risk_distance: edge
corridor: {left_m: 0, right_m: 11.657968}
vehicle:
  wheelbase_m: 2.534971
  max_lateral_accel_g: 0.517403
  speed_mps: 9.769386
  radius_m: 2.916367
  max_heading_deg: 29.755215
  curvature_model: paper
