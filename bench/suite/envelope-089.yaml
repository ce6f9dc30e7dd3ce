# riskpath suite scenario envelope-089 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (70.705694, -7.504519) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [70.705694, -7.504519]
    peak: 1.853095
    decay: 0.0442324
risk_distance: edge
vehicle:
  wheelbase_m: 2.205955
  max_lateral_accel_g: 0.37705
  speed_mps: 10.032132
  radius_m: 1.4321
  max_heading_deg: 59.49518
  curvature_model: lateral_accel
