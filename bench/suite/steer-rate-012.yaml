# riskpath suite scenario steer-rate-012 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 136 deg/s. Path frame: risk at (65.764802, 0.204894) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [65.764802, 0.204894]
    peak: 2.199556
    decay: 0.4856155
risk_distance: edge
vehicle:
  wheelbase_m: 2.237356
  max_lateral_accel_g: 0.266546
  speed_mps: 8.341785
  radius_m: 3.127872
  max_heading_deg: 37.832975
  curvature_model: paper
  max_steer_rate_deg_s: 136.175909
