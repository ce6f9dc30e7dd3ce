# riskpath suite scenario envelope-037 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (73.49071, -6.954333) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [73.49071, -6.954333]
    peak: 0.704419
    decay: 0.0409608
risk_distance: edge
corridor: {left_m: 0, right_m: 12.726766}
vehicle:
  wheelbase_m: 3.439446
  max_lateral_accel_g: 0.166872
  speed_mps: 6.882634
  radius_m: 2.868424
  max_heading_deg: 32.24696
  curvature_model: lateral_accel
