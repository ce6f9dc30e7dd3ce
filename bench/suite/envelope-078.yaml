# riskpath suite scenario envelope-078 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (33.512054, 9.351353) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [33.512054, 9.351353]
    peak: 4.812685
    decay: 0.1557756
risk_distance: edge
corridor: {left_m: 11.418723, right_m: 22.764415}
vehicle:
  wheelbase_m: 1.933408
  max_lateral_accel_g: 0.477354
  speed_mps: 5.62067
  radius_m: 1.652447
  max_heading_deg: 51.572302
  curvature_model: lateral_accel
