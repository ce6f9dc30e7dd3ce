# riskpath suite scenario infeasible-curvature-006 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.155 x the reach bound's edge 11.962 m/s. Path frame: risk at (24.45998, 0.379263) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [24.45998, 0.379263]
    peak: 0.122794
    decay: 0.1073059
risk_distance: center
vehicle:
  wheelbase_m: 2.29313
  max_lateral_accel_g: 0.320331
  speed_mps: 13.818644
  radius_m: 3.724382
  max_heading_deg: 23.477482
  curvature_model: lateral_accel
