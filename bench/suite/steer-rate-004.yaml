# riskpath suite scenario steer-rate-004 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 172 deg/s. Path frame: risk at (25.583963, 2.985915) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [25.583963, 2.985915]
    peak: 4.552367
    decay: 0.3362906
risk_distance: edge
vehicle:
  wheelbase_m: 3.26127
  max_lateral_accel_g: 0.281612
  speed_mps: 3.813186
  radius_m: 2.178781
  max_heading_deg: 54.519485
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 171.685319
