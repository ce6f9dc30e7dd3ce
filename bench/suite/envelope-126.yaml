# riskpath suite scenario envelope-126 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (55.376276, -2.8403) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [55.376276, -2.8403]
    peak: 3.719605
    decay: 0.0403714
risk_distance: edge
corridor: {left_m: 12.00948, right_m: 0}
vehicle:
  wheelbase_m: 3.61271
  max_lateral_accel_g: 0.153718
  speed_mps: 3.06236
  radius_m: 2.966405
  max_heading_deg: 56.79513
  curvature_model: lateral_accel
