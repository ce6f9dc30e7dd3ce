# riskpath suite scenario infeasible-strip-001 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (24.548563, -1.277952) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [24.548563, -1.277952]
    peak: 9.389144
    decay: 0.1073336
risk_distance: edge
corridor: {left_m: 1.603046, right_m: 1.409875}
vehicle:
  wheelbase_m: 3.327406
  max_lateral_accel_g: 0.457551
  speed_mps: 2.109634
  radius_m: 3.310497
  max_heading_deg: 39.443054
  curvature_model: lateral_accel
