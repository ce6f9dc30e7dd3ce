# riskpath suite scenario envelope-154 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (28.188092, -10.464946) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [28.188092, -10.464946]
    peak: 0.905475
    decay: 0.097052
risk_distance: edge
vehicle:
  wheelbase_m: 2.978126
  max_lateral_accel_g: 0.78443
  speed_mps: 13.290712
  radius_m: 3.555459
  max_heading_deg: 27.199991
  curvature_model: lateral_accel
