# riskpath suite scenario envelope-004 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (34.718095, -11.008479) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [34.718095, -11.008479]
    peak: 2.788128
    decay: 0.0067512
risk_distance: edge
corridor: {left_m: 0, right_m: 7.021723}
vehicle:
  wheelbase_m: 2.827375
  max_lateral_accel_g: 0.558447
  speed_mps: 2.561269
  radius_m: 0.907874
  max_heading_deg: 39.241735
  curvature_model: lateral_accel
