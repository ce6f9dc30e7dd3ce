# riskpath suite scenario infeasible-curvature-010 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.441 x the reach bound's edge 8.556 m/s. Path frame: risk at (12.617762, 0.591346) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [12.617762, 0.591346]
    peak: 0.88938
    decay: 0.0819081
risk_distance: edge
vehicle:
  wheelbase_m: 2.417527
  max_lateral_accel_g: 0.58987
  speed_mps: 12.333328
  radius_m: 3.960432
  max_heading_deg: 40.011619
  curvature_model: lateral_accel
