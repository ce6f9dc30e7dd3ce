# riskpath suite scenario infeasible-strip-009 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (7.428029, 0.185736) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.428029, 0.185736]
    peak: 8.57818
    decay: 0.1212396
risk_distance: edge
corridor: {left_m: 0.574473, right_m: 0.906846}
vehicle:
  wheelbase_m: 2.153085
  max_lateral_accel_g: 0.181397
  speed_mps: 1.848138
  radius_m: 2.176321
  max_heading_deg: 30.80492
  curvature_model: lateral_accel
