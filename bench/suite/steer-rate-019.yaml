# riskpath suite scenario steer-rate-019 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 120 deg/s. Path frame: risk at (65.431027, 9.551203) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [65.431027, 9.551203]
    peak: 1.426631
    decay: 0.0254331
risk_distance: edge
vehicle:
  wheelbase_m: 3.155339
  max_lateral_accel_g: 0.438213
  speed_mps: 9.607041
  radius_m: 3.060448
  max_heading_deg: 23.679462
  curvature_model: paper
  max_steer_rate_deg_s: 119.621111
