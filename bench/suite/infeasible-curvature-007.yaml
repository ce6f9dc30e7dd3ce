# riskpath suite scenario infeasible-curvature-007 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.275 x the reach bound's edge 8.842 m/s. Path frame: risk at (13.609145, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [13.609145, 0]
    peak: 0.243856
    decay: 0.0425771
risk_distance: edge
vehicle:
  wheelbase_m: 1.228098
  max_lateral_accel_g: 0.340074
  speed_mps: 11.272172
  radius_m: 2.018434
  max_heading_deg: 43.128997
  curvature_model: lateral_accel
