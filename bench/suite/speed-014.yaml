# riskpath suite scenario speed-014 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (61.559573, 3.04963) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [61.559573, 3.04963]
    peak: 1.213949
    decay: 0.0082502
risk_distance: edge
vehicle:
  wheelbase_m: 2.221007
  max_lateral_accel_g: 0.774308
  speed_mps: 12.580367
  radius_m: 1.85349
  max_heading_deg: 54.638116
  curvature_model: lateral_accel
