# riskpath suite scenario infeasible-strip-004 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (6.495179, -0.361755) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.495179, -0.361755]
    peak: 0.28365
    decay: 0.0183829
risk_distance: edge
corridor: {left_m: 2.091497, right_m: 1.484259}
vehicle:
  wheelbase_m: 3.380497
  max_lateral_accel_g: 0.584901
  speed_mps: 6.739996
  radius_m: 3.467597
  max_heading_deg: 48.195406
  curvature_model: lateral_accel
