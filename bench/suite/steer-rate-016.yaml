# riskpath suite scenario steer-rate-016 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 133 deg/s. Path frame: risk at (22.301015, 5.24002) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [22.301015, 5.24002]
    peak: 0.297294
    decay: 0.1880308
risk_distance: center
vehicle:
  wheelbase_m: 3.657148
  max_lateral_accel_g: 0.100517
  speed_mps: 5.633357
  radius_m: 1.562473
  max_heading_deg: 29.54114
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 133.365483
