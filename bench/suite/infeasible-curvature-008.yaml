# riskpath suite scenario infeasible-curvature-008 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.446 x the reach bound's edge 8.133 m/s. Path frame: risk at (16.944545, 0.101635) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [16.944545, 0.101635]
    peak: 0.423595
    decay: 0.3356552
risk_distance: edge
vehicle:
  wheelbase_m: 3.770323
  max_lateral_accel_g: 0.262139
  speed_mps: 11.764714
  radius_m: 2.971058
  max_heading_deg: 54.872784
  curvature_model: lateral_accel
