# riskpath suite scenario envelope-012 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (12.125113, 10.283047) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [12.125113, 10.283047]
    peak: 0.361545
    decay: 0.0172041
risk_distance: edge
corridor: {left_m: 23.952818, right_m: 11.593057}
vehicle:
  wheelbase_m: 3.606773
  max_lateral_accel_g: 0.620016
  speed_mps: 9.553374
  radius_m: 2.122176
  max_heading_deg: 21.296817
  curvature_model: lateral_accel
