# riskpath suite scenario infeasible-strip-002 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (39.215858, -0.378594) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.215858, -0.378594]
    peak: 0.12235
    decay: 0.0091844
risk_distance: edge
corridor: {left_m: 0.343082, right_m: 0.730668}
vehicle:
  wheelbase_m: 1.918594
  max_lateral_accel_g: 0.139712
  speed_mps: 6.237214
  radius_m: 1.180763
  max_heading_deg: 24.384516
  curvature_model: paper
