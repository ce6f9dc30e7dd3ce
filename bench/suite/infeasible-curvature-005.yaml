# riskpath suite scenario infeasible-curvature-005 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.354 x the reach bound's edge 9.425 m/s. Path frame: risk at (31.427124, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [31.427124, 0]
    peak: 0.109834
    decay: 0.0506088
risk_distance: edge
vehicle:
  wheelbase_m: 1.082353
  max_lateral_accel_g: 0.11385
  speed_mps: 12.761306
  radius_m: 3.134692
  max_heading_deg: 55.378707
  curvature_model: paper
