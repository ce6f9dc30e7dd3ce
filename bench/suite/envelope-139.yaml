# riskpath suite scenario envelope-139 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (50.534726, 5.402569) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [50.534726, 5.402569]
    peak: 1.970282
    decay: 0.0112696
risk_distance: edge
corridor: {left_m: 8.504603, right_m: 1.33747}
vehicle:
  wheelbase_m: 3.71224
  max_lateral_accel_g: 0.434221
  speed_mps: 8.030227
  radius_m: 1.778403
  max_heading_deg: 57.933322
  curvature_model: paper
