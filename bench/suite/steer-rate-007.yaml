# riskpath suite scenario steer-rate-007 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 95 deg/s. Path frame: risk at (65.24193, -4.93259) m; the best-known value is in best_known.json.
frame: local
start: [-68.334143, -295.929265]
heading_deg: 17.877027
risks:
  - position: [-4.72807, -280.596052]
    peak: 3.534425
    decay: 0.0161798
risk_distance: edge
vehicle:
  wheelbase_m: 3.274498
  max_lateral_accel_g: 0.112494
  speed_mps: 3.341995
  radius_m: 2.146497
  max_heading_deg: 28.528766
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 95.09735
