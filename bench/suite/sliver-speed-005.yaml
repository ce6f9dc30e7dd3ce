# riskpath suite scenario sliver-speed-005 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.730 x the reach bound's edge 9.464 m/s. Path frame: risk at (26.90816, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [26.90816, 0]
    peak: 0.64966
    decay: 0.0100285
risk_distance: edge
vehicle:
  wheelbase_m: 1.598615
  max_lateral_accel_g: 0.140958
  speed_mps: 6.910555
  radius_m: 2.824377
  max_heading_deg: 52.031914
  curvature_model: lateral_accel
