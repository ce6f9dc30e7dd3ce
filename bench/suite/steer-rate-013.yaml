# riskpath suite scenario steer-rate-013 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 32 deg/s. Path frame: risk at (9.298543, 8.002244) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.298543, 8.002244]
    peak: 0.114702
    decay: 0.0268023
risk_distance: edge
corridor: {left_m: 0.287755, right_m: 0.948039}
vehicle:
  wheelbase_m: 3.207659
  max_lateral_accel_g: 0.572694
  speed_mps: 4.457427
  radius_m: 3.33715
  max_heading_deg: 31.434967
  curvature_model: paper
  max_steer_rate_deg_s: 32.29927
