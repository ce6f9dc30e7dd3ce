# riskpath suite scenario steer-rate-015 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 112 deg/s. Path frame: risk at (45.221039, -3.298478) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [45.221039, -3.298478]
    peak: 4.223914
    decay: 0.0403408
risk_distance: edge
corridor: {left_m: 0.807745, right_m: 1.471351}
vehicle:
  wheelbase_m: 3.423181
  max_lateral_accel_g: 0.250119
  speed_mps: 14.455805
  radius_m: 2.327254
  max_heading_deg: 37.97036
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 111.684091
