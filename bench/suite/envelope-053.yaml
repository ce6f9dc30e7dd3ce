# riskpath suite scenario envelope-053 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.633459, -0.721673) m; the best-known value is in best_known.json.
frame: local
start: [437.553406, 478.515166]
heading_deg: -150.212786
risks:
  - position: [402.797952, 459.452368]
    peak: 8.458747
    decay: 0.0445164
risk_distance: edge
corridor: {left_m: 25.998875, right_m: 12.158137}
vehicle:
  wheelbase_m: 3.079935
  max_lateral_accel_g: 0.283272
  speed_mps: 4.917305
  radius_m: 1.056933
  max_heading_deg: 43.269831
  curvature_model: lateral_accel
