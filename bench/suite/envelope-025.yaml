# riskpath suite scenario envelope-025 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (3.997585, -8.193769) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.997585, -8.193769]
    peak: 7.892236
    decay: 0.0950281
risk_distance: edge
corridor: {left_m: 22.657881, right_m: 15.800041}
vehicle:
  wheelbase_m: 2.909672
  max_lateral_accel_g: 0.247807
  speed_mps: 1.714529
  radius_m: 3.5496
  max_heading_deg: 27.479175
  curvature_model: lateral_accel
