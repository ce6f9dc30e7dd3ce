# riskpath suite scenario sliver-speed-016 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.599 x the reach bound's edge 4.716 m/s. Path frame: risk at (5.763233, -0.050437) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.763233, -0.050437]
    peak: 0.231191
    decay: 0.0132911
risk_distance: edge
vehicle:
  wheelbase_m: 1.611769
  max_lateral_accel_g: 0.1756
  speed_mps: 2.826891
  radius_m: 0.701453
  max_heading_deg: 58.475456
  curvature_model: lateral_accel
