# riskpath suite scenario infeasible-curvature-002 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.411 x the reach bound's edge 3.696 m/s. Path frame: risk at (7.995086, 0.035646) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.995086, 0.035646]
    peak: 0.931557
    decay: 0.0327768
risk_distance: edge
vehicle:
  wheelbase_m: 3.449991
  max_lateral_accel_g: 0.162052
  speed_mps: 5.213782
  radius_m: 2.008258
  max_heading_deg: 48.316763
  curvature_model: lateral_accel
