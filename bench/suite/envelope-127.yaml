# riskpath suite scenario envelope-127 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (14.466552, 8.188679) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [14.466552, 8.188679]
    peak: 1.093924
    decay: 0.0061395
risk_distance: edge
corridor: {left_m: 14.677418, right_m: 28.119249}
vehicle:
  wheelbase_m: 2.409914
  max_lateral_accel_g: 0.503256
  speed_mps: 6.611317
  radius_m: 3.220171
  max_heading_deg: 24.249363
  curvature_model: paper
