# riskpath suite scenario envelope-124 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (51.692597, 3.30297) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [51.692597, 3.30297]
    peak: 0.26888
    decay: 0.0297239
risk_distance: edge
corridor: {left_m: 16.652377, right_m: 13.74498}
vehicle:
  wheelbase_m: 1.200694
  max_lateral_accel_g: 0.201909
  speed_mps: 11.734212
  radius_m: 3.085142
  max_heading_deg: 53.352983
  curvature_model: lateral_accel
