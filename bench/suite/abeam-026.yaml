# riskpath suite scenario abeam-026 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (51.23304, 7.772574) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [51.23304, 7.772574]
    peak: 2.806546
    decay: 0.0394584
risk_distance: edge
corridor: {left_m: 17.563995, right_m: 10.71336}
vehicle:
  wheelbase_m: 1.371547
  max_lateral_accel_g: 0.779163
  speed_mps: 14.919157
  radius_m: 0.955091
  max_heading_deg: 35.755502
  curvature_model: paper
