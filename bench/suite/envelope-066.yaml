# riskpath suite scenario envelope-066 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (65.204264, -2.471787) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [65.204264, -2.471787]
    peak: 0.914591
    decay: 0.1108324
risk_distance: edge
corridor: {left_m: 0.630494, right_m: 1.446313}
vehicle:
  wheelbase_m: 1.076615
  max_lateral_accel_g: 0.157113
  speed_mps: 13.785654
  radius_m: 0.633076
  max_heading_deg: 31.719524
  curvature_model: lateral_accel
