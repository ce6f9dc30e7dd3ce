# riskpath suite scenario steer-rate-003 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 37 deg/s. Path frame: risk at (42.942417, 2.617415) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [42.942417, 2.617415]
    peak: 1.43224
    decay: 0.1222534
risk_distance: edge
corridor: {left_m: 28.55514, right_m: 25.000299}
vehicle:
  wheelbase_m: 2.325029
  max_lateral_accel_g: 0.430677
  speed_mps: 11.073734
  radius_m: 3.123997
  max_heading_deg: 53.623113
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 37.384277
