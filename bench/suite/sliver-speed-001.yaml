# riskpath suite scenario sliver-speed-001 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.692 x the reach bound's edge 16.781 m/s. Path frame: risk at (21.608457, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [21.608457, 0]
    peak: 0.11731
    decay: 0.2200594
risk_distance: edge
vehicle:
  wheelbase_m: 1.514881
  max_lateral_accel_g: 0.485369
  speed_mps: 11.610483
  radius_m: 1.989709
  max_heading_deg: 58.272248
  curvature_model: lateral_accel
