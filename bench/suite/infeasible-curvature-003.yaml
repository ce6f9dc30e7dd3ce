# riskpath suite scenario infeasible-curvature-003 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.131 x the reach bound's edge 3.587 m/s. Path frame: risk at (6.898903, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.898903, 0]
    peak: 0.263021
    decay: 0.4728626
risk_distance: edge
vehicle:
  wheelbase_m: 3.038286
  max_lateral_accel_g: 0.265604
  speed_mps: 4.056081
  radius_m: 2.80099
  max_heading_deg: 42.537435
  curvature_model: lateral_accel
