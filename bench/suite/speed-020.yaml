# riskpath suite scenario speed-020 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (73.123093, 1.425902) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [73.123093, 1.425902]
    peak: 5.444084
    decay: 0.1586251
risk_distance: edge
corridor: {left_m: 10.452378, right_m: 16.716196}
vehicle:
  wheelbase_m: 3.023018
  max_lateral_accel_g: 0.421551
  speed_mps: 12.318235
  radius_m: 3.770362
  max_heading_deg: 31.629937
  curvature_model: paper
