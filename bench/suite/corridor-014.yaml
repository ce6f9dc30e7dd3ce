# riskpath suite scenario corridor-014 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (56.002915, -2.447636) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [56.002915, -2.447636]
    peak: 6.87957
    decay: 0.1951017
risk_distance: edge
corridor: {left_m: 6.791366, right_m: 0}
vehicle:
  wheelbase_m: 1.551723
  max_lateral_accel_g: 0.169299
  speed_mps: 14.306244
  radius_m: 2.872002
  max_heading_deg: 31.728694
  curvature_model: lateral_accel
