# riskpath suite scenario steer-rate-008 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 51 deg/s. Path frame: risk at (53.572257, -10.36067) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [53.572257, -10.36067]
    peak: 0.108011
    decay: 0.0662169
risk_distance: edge
corridor: {left_m: 27.979688, right_m: 14.320605}
vehicle:
  wheelbase_m: 3.703755
  max_lateral_accel_g: 0.719736
  speed_mps: 1.608853
  radius_m: 3.593503
  max_heading_deg: 59.31423
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 51.175695
