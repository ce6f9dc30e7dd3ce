# riskpath suite scenario envelope-073 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (20.925011, -5.810256) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [20.925011, -5.810256]
    peak: 0.154519
    decay: 0.3992741
risk_distance: edge
corridor: {left_m: 18.799769, right_m: 12.77401}
vehicle:
  wheelbase_m: 2.263706
  max_lateral_accel_g: 0.387794
  speed_mps: 2.532901
  radius_m: 3.741395
  max_heading_deg: 59.921037
  curvature_model: lateral_accel
