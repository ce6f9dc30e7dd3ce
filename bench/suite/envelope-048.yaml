# riskpath suite scenario envelope-048 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (76.892257, 11.208531) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [76.892257, 11.208531]
    peak: 0.178181
    decay: 0.0433557
risk_distance: edge
corridor: {left_m: 24.129707, right_m: 25.350766}
vehicle:
  wheelbase_m: 2.237187
  max_lateral_accel_g: 0.249193
  speed_mps: 12.713624
  radius_m: 0.574187
  max_heading_deg: 25.272371
  curvature_model: lateral_accel
