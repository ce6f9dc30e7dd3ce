# riskpath suite scenario envelope-024 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (6.830671, -6.071462) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.830671, -6.071462]
    peak: 5.347659
    decay: 0.0086772
risk_distance: edge
vehicle:
  wheelbase_m: 2.173801
  max_lateral_accel_g: 0.199598
  speed_mps: 6.665635
  radius_m: 1.800451
  max_heading_deg: 49.746003
  curvature_model: lateral_accel
