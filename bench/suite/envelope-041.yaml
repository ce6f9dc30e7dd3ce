# riskpath suite scenario envelope-041 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (61.303296, -1.149583) m; the best-known value is in best_known.json.
frame: local
start: [-118.994367, 489.094975]
heading_deg: 108.275065
risks:
  - position: [-137.126207, 547.666743]
    peak: 4.999696
    decay: 0.0102526
risk_distance: edge
corridor: {left_m: 0, right_m: 5.598368}
vehicle:
  wheelbase_m: 3.949888
  max_lateral_accel_g: 0.743295
  speed_mps: 10.828239
  radius_m: 3.957433
  max_heading_deg: 38.668003
  curvature_model: lateral_accel
