# riskpath suite scenario infeasible-strip-007 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (56.961617, 2.293266) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [56.961617, 2.293266]
    peak: 0.436453
    decay: 0.0616416
risk_distance: edge
corridor: {left_m: 4.023447, right_m: 0.806494}
vehicle:
  wheelbase_m: 3.1055
  max_lateral_accel_g: 0.57455
  speed_mps: 7.38912
  radius_m: 3.81746
  max_heading_deg: 42.41378
  curvature_model: lateral_accel
