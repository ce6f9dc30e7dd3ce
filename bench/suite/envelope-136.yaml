# riskpath suite scenario envelope-136 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (70.490593, -2.914616) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [70.490593, -2.914616]
    peak: 0.749477
    decay: 0.013413
risk_distance: edge
corridor: {left_m: 9.398573, right_m: 21.496217}
vehicle:
  wheelbase_m: 2.21702
  max_lateral_accel_g: 0.680447
  speed_mps: 3.829848
  radius_m: 2.333067
  max_heading_deg: 39.893326
  curvature_model: paper
