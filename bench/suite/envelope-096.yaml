# riskpath suite scenario envelope-096 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (62.269242, 10.470814) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [62.269242, 10.470814]
    peak: 0.527987
    decay: 0.0588994
risk_distance: center
corridor: {left_m: 27.87604, right_m: 15.680114}
vehicle:
  wheelbase_m: 1.461406
  max_lateral_accel_g: 0.609343
  speed_mps: 3.777238
  radius_m: 0.921781
  max_heading_deg: 25.381282
  curvature_model: lateral_accel
