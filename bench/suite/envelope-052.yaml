# riskpath suite scenario envelope-052 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (42.773063, 0.574106) m; the best-known value is in best_known.json.
frame: local
start: [280.638753, -77.46513]
heading_deg: 96.852492
risks:
  - position: [274.965339, -35.06611]
    peak: 7.255347
    decay: 0.0833201
risk_distance: edge
corridor: {left_m: 16.251193, right_m: 13.340542}
vehicle:
  wheelbase_m: 3.467464
  max_lateral_accel_g: 0.121447
  speed_mps: 2.154236
  radius_m: 3.876826
  max_heading_deg: 27.922344
  curvature_model: lateral_accel
