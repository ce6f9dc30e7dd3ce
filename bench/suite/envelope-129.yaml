# riskpath suite scenario envelope-129 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (24.970537, -5.682719) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [24.970537, -5.682719]
    peak: 0.424178
    decay: 0.018651
risk_distance: edge
corridor: {left_m: 0.335893, right_m: 9.785675}
vehicle:
  wheelbase_m: 2.220355
  max_lateral_accel_g: 0.413113
  speed_mps: 8.827259
  radius_m: 2.954813
  max_heading_deg: 32.972263
  curvature_model: lateral_accel
