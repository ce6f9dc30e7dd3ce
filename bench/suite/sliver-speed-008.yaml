# riskpath suite scenario sliver-speed-008 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.763 x the reach bound's edge 8.487 m/s. Path frame: risk at (21.308038, 0.112604) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [21.308038, 0.112604]
    peak: 0.211991
    decay: 0.0394776
risk_distance: edge
vehicle:
  wheelbase_m: 3.627701
  max_lateral_accel_g: 0.115473
  speed_mps: 6.473145
  radius_m: 1.909638
  max_heading_deg: 43.008415
  curvature_model: lateral_accel
