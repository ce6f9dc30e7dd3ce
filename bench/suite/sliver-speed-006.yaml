# riskpath suite scenario sliver-speed-006 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.619 x the reach bound's edge 9.940 m/s. Path frame: risk at (19.620449, -1.178944) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [19.620449, -1.178944]
    peak: 3.618158
    decay: 0.3512059
risk_distance: center
vehicle:
  wheelbase_m: 2.78147
  max_lateral_accel_g: 0.207774
  speed_mps: 6.153124
  radius_m: 3.18431
  max_heading_deg: 37.252846
  curvature_model: lateral_accel
