# riskpath suite scenario steer-rate-002 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 139 deg/s. Path frame: risk at (50.693646, 7.806932) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [50.693646, 7.806932]
    peak: 0.189444
    decay: 0.0205964
risk_distance: edge
corridor: {left_m: 10.95396, right_m: 1.244497}
vehicle:
  wheelbase_m: 1.444005
  max_lateral_accel_g: 0.312916
  speed_mps: 2.590352
  radius_m: 1.68578
  max_heading_deg: 27.612825
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 138.755818
