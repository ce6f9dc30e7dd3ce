# riskpath suite scenario envelope-087 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (9.097002, -6.056541) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.097002, -6.056541]
    peak: 1.111422
    decay: 0.0103508
risk_distance: edge
corridor: {left_m: 0.704499, right_m: 1.424347}
vehicle:
  wheelbase_m: 3.000332
  max_lateral_accel_g: 0.475307
  speed_mps: 13.498686
  radius_m: 1.705438
  max_heading_deg: 44.480989
  curvature_model: lateral_accel
