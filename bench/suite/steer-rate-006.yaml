# riskpath suite scenario steer-rate-006 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 75 deg/s. Path frame: risk at (68.284186, -3.072212) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [68.284186, -3.072212]
    peak: 1.47053
    decay: 0.0628853
risk_distance: edge
vehicle:
  wheelbase_m: 1.644457
  max_lateral_accel_g: 0.560335
  speed_mps: 7.885807
  radius_m: 3.770269
  max_heading_deg: 25.71352
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 74.917526
