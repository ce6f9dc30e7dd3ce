# riskpath suite scenario envelope-068 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (64.273519, -2.616015) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [64.273519, -2.616015]
    peak: 2.384011
    decay: 0.0402324
risk_distance: edge
corridor: {left_m: 1.757905, right_m: 0.890512}
vehicle:
  wheelbase_m: 3.497122
  max_lateral_accel_g: 0.203084
  speed_mps: 12.259008
  radius_m: 1.879231
  max_heading_deg: 51.603439
  curvature_model: lateral_accel
