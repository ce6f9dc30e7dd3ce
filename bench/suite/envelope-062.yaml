# riskpath suite scenario envelope-062 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (17.200762, -7.265508) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [17.200762, -7.265508]
    peak: 0.13237
    decay: 0.0127261
risk_distance: edge
vehicle:
  wheelbase_m: 1.521343
  max_lateral_accel_g: 0.506732
  speed_mps: 13.682044
  radius_m: 0.783217
  max_heading_deg: 43.582487
  curvature_model: lateral_accel
