# riskpath suite scenario infeasible-side-001 (category infeasible-side; scripts/make-suite --seed 20250126)
# infeasible: one-sided corridor that ends within R_V of the risk. Path frame: risk at (47.008267, 1.402685) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [47.008267, 1.402685]
    peak: 4.72028
    decay: 0.0438646
risk_distance: edge
corridor: {left_m: 0, right_m: 0.541402}
vehicle:
  wheelbase_m: 2.149282
  max_lateral_accel_g: 0.637493
  speed_mps: 2.489214
  radius_m: 3.085856
  max_heading_deg: 51.752298
  curvature_model: lateral_accel
