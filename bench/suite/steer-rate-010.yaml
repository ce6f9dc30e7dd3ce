# riskpath suite scenario steer-rate-010 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 49 deg/s. Path frame: risk at (39.366329, -6.186275) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.366329, -6.186275]
    peak: 4.344026
    decay: 0.0087535
risk_distance: edge
vehicle:
  wheelbase_m: 1.967201
  max_lateral_accel_g: 0.674794
  speed_mps: 11.517186
  radius_m: 0.513664
  max_heading_deg: 45.403496
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 49.284268
