# riskpath suite scenario infeasible-side-004 (category infeasible-side; scripts/make-suite --seed 20250126)
# infeasible: one-sided corridor that ends within R_V of the risk. Path frame: risk at (40.197576, 0.450415) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [40.197576, 0.450415]
    peak: 0.541621
    decay: 0.025854
risk_distance: edge
corridor: {left_m: 0, right_m: 1.255826}
vehicle:
  wheelbase_m: 3.355
  max_lateral_accel_g: 0.478568
  speed_mps: 1.127277
  radius_m: 2.045471
  max_heading_deg: 37.095008
  curvature_model: paper
