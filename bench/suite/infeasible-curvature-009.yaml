# riskpath suite scenario infeasible-curvature-009 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.179 x the reach bound's edge 6.246 m/s. Path frame: risk at (5.254198, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.254198, 0]
    peak: 5.060076
    decay: 0.0152219
risk_distance: edge
vehicle:
  wheelbase_m: 1.667325
  max_lateral_accel_g: 0.77389
  speed_mps: 7.362871
  radius_m: 1.444038
  max_heading_deg: 48.054277
  curvature_model: lateral_accel
