# riskpath suite scenario sliver-corridor-010 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 1.85% beyond the clearance need on the right. Path frame: risk at (35.821949, -1.017157) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [35.821949, -1.017157]
    peak: 1.97588
    decay: 0.0591261
risk_distance: edge
corridor: {left_m: 0, right_m: 4.062902}
vehicle:
  wheelbase_m: 3.811768
  max_lateral_accel_g: 0.15172
  speed_mps: 1.078685
  radius_m: 2.990396
  max_heading_deg: 32.283042
  curvature_model: lateral_accel
