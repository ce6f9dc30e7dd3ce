# riskpath suite scenario abeam-022 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (34.095326, -7.505964) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [34.095326, -7.505964]
    peak: 0.570468
    decay: 0.1484706
risk_distance: edge
vehicle:
  wheelbase_m: 2.484459
  max_lateral_accel_g: 0.393737
  speed_mps: 5.965606
  radius_m: 2.308534
  max_heading_deg: 34.622901
  curvature_model: lateral_accel
