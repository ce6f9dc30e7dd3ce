# riskpath suite scenario abeam-020 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (57.452088, 7.027155) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [57.452088, 7.027155]
    peak: 6.054733
    decay: 0.1406964
risk_distance: edge
vehicle:
  wheelbase_m: 2.309419
  max_lateral_accel_g: 0.753322
  speed_mps: 9.623728
  radius_m: 0.819088
  max_heading_deg: 50.365078
  curvature_model: lateral_accel
