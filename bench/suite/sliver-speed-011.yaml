# riskpath suite scenario sliver-speed-011 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.723 x the reach bound's edge 14.923 m/s. Path frame: risk at (31.28299, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [31.28299, 0]
    peak: 0.878883
    decay: 0.023344
risk_distance: edge
vehicle:
  wheelbase_m: 2.840227
  max_lateral_accel_g: 0.304212
  speed_mps: 10.786519
  radius_m: 3.314205
  max_heading_deg: 32.187303
  curvature_model: lateral_accel
