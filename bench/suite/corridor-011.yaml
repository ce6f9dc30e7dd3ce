# riskpath suite scenario corridor-011 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (41.049282, 2.229405) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [41.049282, 2.229405]
    peak: 6.86679
    decay: 0.0367205
risk_distance: edge
corridor: {left_m: 12.606934, right_m: 19.258135}
vehicle:
  wheelbase_m: 1.964722
  max_lateral_accel_g: 0.697993
  speed_mps: 14.101195
  radius_m: 2.931687
  max_heading_deg: 27.130195
  curvature_model: lateral_accel
