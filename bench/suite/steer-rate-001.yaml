# riskpath suite scenario steer-rate-001 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 156 deg/s. Path frame: risk at (5.147366, -8.222421) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.147366, -8.222421]
    peak: 0.240495
    decay: 0.0969404
risk_distance: edge
vehicle:
  wheelbase_m: 3.220411
  max_lateral_accel_g: 0.596151
  speed_mps: 5.884685
  radius_m: 2.857259
  max_heading_deg: 28.026081
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 155.982143
