# riskpath suite scenario sliver-speed-004 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.552 x the reach bound's edge 12.502 m/s. Path frame: risk at (15.375771, 0.339373) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [15.375771, 0.339373]
    peak: 0.562849
    decay: 0.3153399
risk_distance: center
vehicle:
  wheelbase_m: 1.98694
  max_lateral_accel_g: 0.482187
  speed_mps: 6.899861
  radius_m: 2.154519
  max_heading_deg: 27.619762
  curvature_model: paper
