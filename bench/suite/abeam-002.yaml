# riskpath suite scenario abeam-002 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (22.925358, 7.921798) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [22.925358, 7.921798]
    peak: 0.163268
    decay: 0.0130483
risk_distance: edge
corridor: {left_m: 17.505022, right_m: 23.857254}
vehicle:
  wheelbase_m: 2.589301
  max_lateral_accel_g: 0.791176
  speed_mps: 12.26166
  radius_m: 0.602071
  max_heading_deg: 22.794109
  curvature_model: paper
