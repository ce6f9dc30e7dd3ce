# riskpath suite scenario envelope-102 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (72.151862, 8.793297) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [72.151862, 8.793297]
    peak: 6.524105
    decay: 0.0092705
risk_distance: edge
vehicle:
  wheelbase_m: 1.336875
  max_lateral_accel_g: 0.187119
  speed_mps: 2.085323
  radius_m: 3.295909
  max_heading_deg: 27.367628
  curvature_model: lateral_accel
