# riskpath suite scenario speed-008 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (32.413446, 9.034611) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [32.413446, 9.034611]
    peak: 6.216366
    decay: 0.0276687
risk_distance: edge
vehicle:
  wheelbase_m: 1.02833
  max_lateral_accel_g: 0.501992
  speed_mps: 13.903168
  radius_m: 3.55886
  max_heading_deg: 42.67066
  curvature_model: lateral_accel
