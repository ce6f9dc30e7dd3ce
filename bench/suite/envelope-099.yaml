# riskpath suite scenario envelope-099 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (48.651774, -1.840758) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [48.651774, -1.840758]
    peak: 2.071587
    decay: 0.0132086
risk_distance: edge
vehicle:
  wheelbase_m: 2.302293
  max_lateral_accel_g: 0.160837
  speed_mps: 14.583829
  radius_m: 2.187714
  max_heading_deg: 34.751144
  curvature_model: lateral_accel
