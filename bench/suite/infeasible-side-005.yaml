# riskpath suite scenario infeasible-side-005 (category infeasible-side; scripts/make-suite --seed 20250126)
# infeasible: one-sided corridor that ends within R_V of the risk. Path frame: risk at (25.81228, -1.75026) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [25.81228, -1.75026]
    peak: 1.965164
    decay: 0.005767
risk_distance: edge
corridor: {left_m: 1.212077, right_m: 0}
vehicle:
  wheelbase_m: 2.125177
  max_lateral_accel_g: 0.1989
  speed_mps: 2.394463
  radius_m: 3.932558
  max_heading_deg: 34.533113
  curvature_model: lateral_accel
