# riskpath suite scenario infeasible-side-003 (category infeasible-side; scripts/make-suite --seed 20250126)
# infeasible: one-sided corridor that ends within R_V of the risk. Path frame: risk at (36.556358, -2.28099) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [36.556358, -2.28099]
    peak: 0.138626
    decay: 0.0454433
risk_distance: edge
corridor: {left_m: 0.676873, right_m: 0}
vehicle:
  wheelbase_m: 2.134417
  max_lateral_accel_g: 0.73814
  speed_mps: 4.9589
  radius_m: 3.020889
  max_heading_deg: 39.064463
  curvature_model: lateral_accel
