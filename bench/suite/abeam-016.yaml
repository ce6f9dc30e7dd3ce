# riskpath suite scenario abeam-016 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (68.948463, -9.343376) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [68.948463, -9.343376]
    peak: 0.151601
    decay: 0.0270917
risk_distance: edge
vehicle:
  wheelbase_m: 2.848196
  max_lateral_accel_g: 0.187669
  speed_mps: 9.512182
  radius_m: 1.959314
  max_heading_deg: 47.345695
  curvature_model: lateral_accel
