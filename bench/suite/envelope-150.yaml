# riskpath suite scenario envelope-150 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (14.086693, -3.087186) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [14.086693, -3.087186]
    peak: 1.281418
    decay: 0.0117604
risk_distance: edge
vehicle:
  wheelbase_m: 2.786997
  max_lateral_accel_g: 0.115296
  speed_mps: 2.96135
  radius_m: 1.038874
  max_heading_deg: 32.495316
  curvature_model: lateral_accel
