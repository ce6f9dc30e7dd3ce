# riskpath suite scenario envelope-145 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (9.007369, 6.891125) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.007369, 6.891125]
    peak: 0.12614
    decay: 0.0050108
risk_distance: edge
corridor: {left_m: 8.217532, right_m: 18.282424}
vehicle:
  wheelbase_m: 2.436055
  max_lateral_accel_g: 0.333247
  speed_mps: 4.18819
  radius_m: 3.220442
  max_heading_deg: 55.472771
  curvature_model: lateral_accel
