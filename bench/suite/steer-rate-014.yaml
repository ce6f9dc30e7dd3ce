# riskpath suite scenario steer-rate-014 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 170 deg/s. Path frame: risk at (3.091349, -6.795806) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.091349, -6.795806]
    peak: 0.126741
    decay: 0.4728118
risk_distance: edge
corridor: {left_m: 0.993277, right_m: 0.376838}
vehicle:
  wheelbase_m: 1.118313
  max_lateral_accel_g: 0.454387
  speed_mps: 8.100191
  radius_m: 0.616341
  max_heading_deg: 52.364459
  curvature_model: paper
  max_steer_rate_deg_s: 170.300566
