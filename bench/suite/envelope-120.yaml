# riskpath suite scenario envelope-120 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (49.784461, 9.614398) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [49.784461, 9.614398]
    peak: 2.666679
    decay: 0.1498136
risk_distance: edge
corridor: {left_m: 21.069206, right_m: 17.824368}
vehicle:
  wheelbase_m: 3.648312
  max_lateral_accel_g: 0.506884
  speed_mps: 1.037974
  radius_m: 0.996758
  max_heading_deg: 57.423919
  curvature_model: lateral_accel
