# riskpath suite scenario sliver-speed-014 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.558 x the reach bound's edge 24.219 m/s. Path frame: risk at (37.701233, -0.111959) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [37.701233, -0.111959]
    peak: 0.387929
    decay: 0.0770586
risk_distance: edge
vehicle:
  wheelbase_m: 3.11724
  max_lateral_accel_g: 0.196434
  speed_mps: 13.5222
  radius_m: 1.280086
  max_heading_deg: 43.090092
  curvature_model: lateral_accel
