# riskpath suite scenario sliver-speed-007 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.862 x the reach bound's edge 7.373 m/s. Path frame: risk at (10.907629, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10.907629, 0]
    peak: 0.755976
    decay: 0.0118961
risk_distance: edge
vehicle:
  wheelbase_m: 2.813221
  max_lateral_accel_g: 0.526252
  speed_mps: 6.357
  radius_m: 3.043587
  max_heading_deg: 42.335984
  curvature_model: lateral_accel
