# riskpath suite scenario abeam-030 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (33.486984, 9.987551) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [33.486984, 9.987551]
    peak: 3.786556
    decay: 0.0303157
risk_distance: edge
corridor: {left_m: 10.32567, right_m: 13.115239}
vehicle:
  wheelbase_m: 2.925056
  max_lateral_accel_g: 0.111975
  speed_mps: 11.319463
  radius_m: 3.461098
  max_heading_deg: 56.620304
  curvature_model: lateral_accel
