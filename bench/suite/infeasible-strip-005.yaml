# riskpath suite scenario infeasible-strip-005 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (38.351583, -1.981657) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [38.351583, -1.981657]
    peak: 7.630025
    decay: 0.0135317
risk_distance: edge
corridor: {left_m: 1.172867, right_m: 3.562128}
vehicle:
  wheelbase_m: 1.410882
  max_lateral_accel_g: 0.104828
  speed_mps: 4.192925
  radius_m: 3.848828
  max_heading_deg: 38.408589
  curvature_model: lateral_accel
