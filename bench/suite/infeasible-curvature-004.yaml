# riskpath suite scenario infeasible-curvature-004 (category infeasible-curvature; scripts/make-suite --seed 20250126)
# infeasible: speed 1.076 x the reach bound's edge 3.963 m/s. Path frame: risk at (7.674344, 0.901955) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.674344, 0.901955]
    peak: 0.360947
    decay: 0.0169711
risk_distance: edge
vehicle:
  wheelbase_m: 2.628595
  max_lateral_accel_g: 0.183544
  speed_mps: 4.262702
  radius_m: 2.742909
  max_heading_deg: 28.771909
  curvature_model: paper
