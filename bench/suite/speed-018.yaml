# riskpath suite scenario speed-018 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (35.435374, -2.741085) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [35.435374, -2.741085]
    peak: 3.805717
    decay: 0.0058623
risk_distance: edge
corridor: {left_m: 16.050581, right_m: 19.461576}
vehicle:
  wheelbase_m: 2.595254
  max_lateral_accel_g: 0.44734
  speed_mps: 13.636257
  radius_m: 3.712475
  max_heading_deg: 22.630249
  curvature_model: lateral_accel
