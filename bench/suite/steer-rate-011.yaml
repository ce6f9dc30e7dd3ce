# riskpath suite scenario steer-rate-011 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 33 deg/s. Path frame: risk at (10.259295, 2.182675) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10.259295, 2.182675]
    peak: 1.277586
    decay: 0.0508124
risk_distance: edge
corridor: {left_m: 1.459929, right_m: 1.806016}
vehicle:
  wheelbase_m: 3.720381
  max_lateral_accel_g: 0.396594
  speed_mps: 6.212487
  radius_m: 1.860654
  max_heading_deg: 22.781039
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 32.850503
