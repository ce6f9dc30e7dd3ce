# riskpath suite scenario speed-012 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (70.473828, 7.582959) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [70.473828, 7.582959]
    peak: 0.317953
    decay: 0.0750602
risk_distance: center
vehicle:
  wheelbase_m: 2.138713
  max_lateral_accel_g: 0.577227
  speed_mps: 14.349137
  radius_m: 0.877168
  max_heading_deg: 52.836056
  curvature_model: lateral_accel
