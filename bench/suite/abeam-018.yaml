# riskpath suite scenario abeam-018 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (59.580645, -10.873089) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [59.580645, -10.873089]
    peak: 5.044178
    decay: 0.0129771
risk_distance: edge
vehicle:
  wheelbase_m: 2.498453
  max_lateral_accel_g: 0.769622
  speed_mps: 12.274702
  radius_m: 1.78605
  max_heading_deg: 48.945056
  curvature_model: lateral_accel
