# riskpath suite scenario envelope-122 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (58.764905, 3.579644) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [58.764905, 3.579644]
    peak: 0.811927
    decay: 0.1827159
risk_distance: edge
corridor: {left_m: 8.794223, right_m: 0.174405}
vehicle:
  wheelbase_m: 1.89022
  max_lateral_accel_g: 0.214071
  speed_mps: 11.266122
  radius_m: 3.862806
  max_heading_deg: 42.507761
  curvature_model: lateral_accel
