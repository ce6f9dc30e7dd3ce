# riskpath suite scenario infeasible-curvature-001 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.224 x the reach bound's edge 10.390 m/s. Path frame: risk at (13.643668, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [13.643668, 0]
    peak: 9.467648
    decay: 0.0774326
risk_distance: edge
vehicle:
  wheelbase_m: 3.575381
  max_lateral_accel_g: 0.513322
  speed_mps: 12.717113
  radius_m: 2.227814
  max_heading_deg: 44.131236
  curvature_model: lateral_accel
