# riskpath suite scenario infeasible-strip-006 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (11.691497, -1.10597) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [11.691497, -1.10597]
    peak: 1.481829
    decay: 0.0424159
risk_distance: edge
corridor: {left_m: 0.635584, right_m: 2.5451}
vehicle:
  wheelbase_m: 3.85289
  max_lateral_accel_g: 0.315645
  speed_mps: 4.316161
  radius_m: 2.629117
  max_heading_deg: 38.810833
  curvature_model: paper
