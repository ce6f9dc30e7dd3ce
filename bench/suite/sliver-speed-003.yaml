# riskpath suite scenario sliver-speed-003 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.667 x the reach bound's edge 15.372 m/s. Path frame: risk at (28.989447, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [28.989447, 0]
    peak: 0.642619
    decay: 0.0051821
risk_distance: edge
vehicle:
  wheelbase_m: 1.083203
  max_lateral_accel_g: 0.336388
  speed_mps: 10.246002
  radius_m: 2.963897
  max_heading_deg: 52.964887
  curvature_model: lateral_accel
