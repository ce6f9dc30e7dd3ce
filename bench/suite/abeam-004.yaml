# riskpath suite scenario abeam-004 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (61.337086, 11.14035) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [61.337086, 11.14035]
    peak: 0.245331
    decay: 0.1524625
risk_distance: edge
corridor: {left_m: 17.615844, right_m: 19.282253}
vehicle:
  wheelbase_m: 3.998988
  max_lateral_accel_g: 0.28988
  speed_mps: 8.50506
  radius_m: 0.967121
  max_heading_deg: 48.455207
  curvature_model: lateral_accel
