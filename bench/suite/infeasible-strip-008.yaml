# riskpath suite scenario infeasible-strip-008 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (5.624969, -1.59672) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.624969, -1.59672]
    peak: 1.317362
    decay: 0.2402674
risk_distance: center
corridor: {left_m: 0.727297, right_m: 3.634676}
vehicle:
  wheelbase_m: 2.719196
  max_lateral_accel_g: 0.323195
  speed_mps: 1.404919
  radius_m: 3.240655
  max_heading_deg: 22.915022
  curvature_model: lateral_accel
