# riskpath suite scenario abeam-007 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (5.264696, 8.853247) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.264696, 8.853247]
    peak: 0.138851
    decay: 0.0920671
risk_distance: center
vehicle:
  wheelbase_m: 2.396364
  max_lateral_accel_g: 0.730328
  speed_mps: 9.308184
  radius_m: 1.846485
  max_heading_deg: 41.997592
  curvature_model: lateral_accel
