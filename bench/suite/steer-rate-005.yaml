# riskpath suite scenario steer-rate-005 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 108 deg/s. Path frame: risk at (35.737888, -2.860593) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [35.737888, -2.860593]
    peak: 0.606215
    decay: 0.0170814
risk_distance: edge
vehicle:
  wheelbase_m: 1.969142
  max_lateral_accel_g: 0.607995
  speed_mps: 3.029215
  radius_m: 2.307981
  max_heading_deg: 41.573428
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 107.659579
