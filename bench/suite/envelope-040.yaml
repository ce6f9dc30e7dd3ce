# riskpath suite scenario envelope-040 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (50.585627, -3.503507) m; the best-known value is in best_known.json.
frame: local
start: [459.935809, -108.262642]
heading_deg: -28.96058
risks:
  - position: [502.499432, -135.821999]
    peak: 1.330735
    decay: 0.0165969
risk_distance: edge
vehicle:
  wheelbase_m: 3.183733
  max_lateral_accel_g: 0.281062
  speed_mps: 7.416143
  radius_m: 0.991159
  max_heading_deg: 55.343359
  curvature_model: paper
