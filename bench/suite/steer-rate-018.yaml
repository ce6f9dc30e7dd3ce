# riskpath suite scenario steer-rate-018 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 157 deg/s. Path frame: risk at (66.74641, 11.915895) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [66.74641, 11.915895]
    peak: 2.693449
    decay: 0.0129961
risk_distance: edge
corridor: {left_m: 13.99974, right_m: 0.31856}
vehicle:
  wheelbase_m: 2.663146
  max_lateral_accel_g: 0.186778
  speed_mps: 3.660213
  radius_m: 0.930062
  max_heading_deg: 53.017039
  curvature_model: paper
  max_steer_rate_deg_s: 157.262703
