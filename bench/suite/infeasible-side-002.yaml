# riskpath suite scenario infeasible-side-002 (category infeasible-side; scripts/make-suite --seed 20250126)
# infeasible: one-sided corridor that ends within R_V of the risk. Path frame: risk at (41.250199, -0.456891) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [41.250199, -0.456891]
    peak: 7.412208
    decay: 0.0097119
risk_distance: edge
corridor: {left_m: 2.164225, right_m: 0}
vehicle:
  wheelbase_m: 1.665164
  max_lateral_accel_g: 0.336301
  speed_mps: 6.506113
  radius_m: 2.884044
  max_heading_deg: 53.300144
  curvature_model: lateral_accel
