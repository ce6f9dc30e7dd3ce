# riskpath suite scenario envelope-083 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (7.910852, 9.125598) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.910852, 9.125598]
    peak: 0.475253
    decay: 0.2038539
risk_distance: edge
corridor: {left_m: 10.753405, right_m: 27.31812}
vehicle:
  wheelbase_m: 1.544411
  max_lateral_accel_g: 0.709865
  speed_mps: 3.368802
  radius_m: 3.257269
  max_heading_deg: 27.867588
  curvature_model: lateral_accel
