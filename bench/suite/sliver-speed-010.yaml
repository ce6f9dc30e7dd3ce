# riskpath suite scenario sliver-speed-010 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.851 x the reach bound's edge 13.469 m/s. Path frame: risk at (16.499083, 0.708816) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [16.499083, 0.708816]
    peak: 0.559867
    decay: 0.0444451
risk_distance: edge
vehicle:
  wheelbase_m: 1.620443
  max_lateral_accel_g: 0.636227
  speed_mps: 11.468382
  radius_m: 3.09834
  max_heading_deg: 58.785667
  curvature_model: lateral_accel
