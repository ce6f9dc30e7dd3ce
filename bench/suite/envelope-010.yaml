# riskpath suite scenario envelope-010 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (54.45676, -7.143742) m; the best-known value is in best_known.json.
frame: local
start: [-420.827402, 144.184763]
heading_deg: 70.838078
risks:
  - position: [-396.204631, 193.279477]
    peak: 4.122643
    decay: 0.2605213
risk_distance: edge
corridor: {left_m: 14.751777, right_m: 9.899974}
vehicle:
  wheelbase_m: 3.158243
  max_lateral_accel_g: 0.369097
  speed_mps: 8.498985
  radius_m: 3.499474
  max_heading_deg: 45.745407
  curvature_model: lateral_accel
