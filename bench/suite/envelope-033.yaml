# riskpath suite scenario envelope-033 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (27.132809, -2.654259) m; the best-known value is in best_known.json.
frame: local
start: [281.588563, 287.10211]
heading_deg: 113.463763
risks:
  - position: [273.219904, 313.048207]
    peak: 1.028793
    decay: 0.0183734
risk_distance: center
vehicle:
  wheelbase_m: 3.188178
  max_lateral_accel_g: 0.4192
  speed_mps: 5.1106
  radius_m: 1.488871
  max_heading_deg: 38.529708
  curvature_model: lateral_accel
