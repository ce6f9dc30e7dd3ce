# riskpath suite scenario infeasible-side-006 (category infeasible-side; scripts/make-suite --seed 20250126)
# infeasible: one-sided corridor that ends within R_V of the risk. Path frame: risk at (5.477874, -2.615519) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.477874, -2.615519]
    peak: 7.34169
    decay: 0.0360792
risk_distance: edge
corridor: {left_m: 0.269318, right_m: 0}
vehicle:
  wheelbase_m: 1.712582
  max_lateral_accel_g: 0.726784
  speed_mps: 7.894184
  radius_m: 2.944348
  max_heading_deg: 49.902081
  curvature_model: lateral_accel
