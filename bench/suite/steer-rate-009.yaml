# riskpath suite scenario steer-rate-009 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 133 deg/s. Path frame: risk at (21.66711, -4.760179) m; the best-known value is in best_known.json.
frame: local
start: [405.187431, 83.687071]
heading_deg: 117.519275
risks:
  - position: [399.397798, 105.102091]
    peak: 0.179677
    decay: 0.0077003
risk_distance: edge
vehicle:
  wheelbase_m: 2.551557
  max_lateral_accel_g: 0.55199
  speed_mps: 5.883447
  radius_m: 3.006582
  max_heading_deg: 43.679262
  curvature_model: paper
  max_steer_rate_deg_s: 132.827576
