# riskpath suite scenario envelope-161 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (67.396384, -3.051358) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [67.396384, -3.051358]
    peak: 2.054614
    decay: 0.0558013
risk_distance: edge
corridor: {left_m: 0, right_m: 11.714545}
vehicle:
  wheelbase_m: 2.366528
  max_lateral_accel_g: 0.106774
  speed_mps: 6.542349
  radius_m: 1.04953
  max_heading_deg: 24.420072
  curvature_model: lateral_accel
